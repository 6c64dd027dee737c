<launch>
  <!-- The whole stack: world, planner, controller, collision monitor, behavior-tree navigator,
       the agents' trigger and (by default) the offline rule-based agents backend. -->
  <arg name="scenario" default="fire_truck_blockage" doc="name of a file in config/scenarios/"/>
  <arg name="scenario_file" default="$(find prompts_to_pavement)/config/scenarios/$(arg scenario).yaml"/>
  <arg name="use_sim_time" default="true"/>
  <arg name="real_time_factor" default="1.0" doc="sim seconds per wall second (at most, in lockstep)"/>
  <arg name="lockstep" default="true"
       doc="the sim steps only when the navigator and the controller have done their cycle for
            its time, so runs end alike on a fast and a loaded machine; false: real time (the
            clock runs on, for demos with rviz at a steady pace)"/>
  <arg name="lockstep_timeout" default="10.0"
       doc="wall seconds a sim step waits for a node that has not reported meanwhile (one that
            hangs or is gone); the trigger reports every second while the agents and the
            verification work, so the clock stands still however long they take"/>
  <arg name="rviz" default="false"/>
  <arg name="auto_goal" default="true" doc="drive to the scenario's goal without waiting for one"/>
  <arg name="base_url" default="" doc="chat-completions endpoint; empty: config/agents.yaml"/>
  <arg name="model" default="" doc="model name; empty: config/agents.yaml"/>
  <arg name="agents_config" default="$(find prompts_to_pavement)/config/agents.yaml"
       doc="the agents' configuration (endpoint, budgets, verification), as the headless
            runner's --agents-config"/>
  <arg name="patch_library" default=""
       doc="a SQLite library of verified patches, looked up before the agents (docs/patch_library.md); empty: none"/>
  <arg name="verify" default=""
       doc="true: verify each patch before the swap; false: do not; empty: as agents_config says"/>
  <arg name="offline_agents" default="true" doc="start the rule-based offline backend"/>
  <arg name="offline_port" default="0"
       doc="the offline backend's port; 0: a free one, so that stacks run side by side"/>
  <arg name="record" default="false" doc="rosbag the key topics to ~/.ros/p2p_*.bag"/>
  <arg name="btlog_dir" default=""
       doc="a folder for the navigator's .btlog files (one per tree version, Groot2 replays
            them; p2p_btlog reads them); empty: none"/>
  <arg name="groot" default="false" doc="serve the running tree to Groot2 (docs/monitoring.md)"/>
  <arg name="groot_port" default="1667" doc="Groot2's request port"/>
  <arg name="groot_publisher_port" default="1668" doc="the port of the status publications"/>

  <include file="$(find prompts_to_pavement)/launch/sim.launch">
    <arg name="scenario_file" value="$(arg scenario_file)"/>
    <arg name="use_sim_time" value="$(arg use_sim_time)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="lockstep_wait_for" value="/bt_navigator"/>
    <arg name="lockstep_timeout" value="$(arg lockstep_timeout)"/>
    <arg name="rviz" value="$(arg rviz)"/>
  </include>

  <!-- The servers respawn: the navigator waits for a lost one and resumes when it is back,
       and the sim keeps running meanwhile. -->
  <node pkg="prompts_to_pavement" type="planner_server" name="planner_server" output="screen"
        respawn="true" respawn_delay="2">
    <param name="scenario" value="$(arg scenario_file)"/>
    <param name="vehicle" value="$(find prompts_to_pavement)/config/vehicle.yaml"/>
    <param name="perception" value="$(find prompts_to_pavement)/config/perception.yaml"/>
    <param name="navigation" value="$(find prompts_to_pavement)/config/navigation.yaml"/>
  </node>

  <node pkg="prompts_to_pavement" type="controller_server" name="controller_server"
        output="screen" respawn="true" respawn_delay="2">
    <param name="scenario" value="$(arg scenario_file)"/>
    <param name="vehicle" value="$(find prompts_to_pavement)/config/vehicle.yaml"/>
    <param name="perception" value="$(find prompts_to_pavement)/config/perception.yaml"/>
    <param name="navigation" value="$(find prompts_to_pavement)/config/navigation.yaml"/>
    <param name="mppi" value="$(find prompts_to_pavement)/config/mppi.yaml"/>
  </node>

  <!-- Every command reaches the car through it: the controller server and the navigator
       publish /cmd_vel_raw, the monitor publishes the sim's /cmd_vel. A lost monitor stops the
       car (the sim brakes when commands stop coming) until it respawns. -->
  <node pkg="prompts_to_pavement" type="collision_monitor" name="collision_monitor"
        output="screen" respawn="true" respawn_delay="1">
    <param name="vehicle" value="$(find prompts_to_pavement)/config/vehicle.yaml"/>
    <param name="config" value="$(find prompts_to_pavement)/config/collision_monitor.yaml"/>
  </node>

  <node pkg="prompts_to_pavement" type="bt_navigator" name="bt_navigator" output="screen">
    <param name="scenario" value="$(arg scenario_file)"/>
    <param name="vehicle" value="$(find prompts_to_pavement)/config/vehicle.yaml"/>
    <param name="perception" value="$(find prompts_to_pavement)/config/perception.yaml"/>
    <param name="navigation" value="$(find prompts_to_pavement)/config/navigation.yaml"/>
    <param name="tree" value="$(find prompts_to_pavement)/trees/navigate_to_pose_w_replanning_and_recovery.xml"/>
    <param name="auto_goal" value="$(arg auto_goal)"/>
    <param name="btlog_dir" value="$(arg btlog_dir)"/>
    <param name="groot" value="$(arg groot)"/>
    <param name="groot_port" value="$(arg groot_port)"/>
    <param name="groot_publisher_port" value="$(arg groot_publisher_port)"/>
  </node>

  <node pkg="prompts_to_pavement" type="trigger" name="trigger" output="screen">
    <param name="package_root" value="$(find prompts_to_pavement)"/>
    <param name="agents_config" value="$(arg agents_config)"/>
    <param name="scenario" value="$(arg scenario_file)"/>
    <param name="vehicle" value="$(find prompts_to_pavement)/config/vehicle.yaml"/>
    <param name="perception" value="$(find prompts_to_pavement)/config/perception.yaml"/>
    <param name="base_url" value="$(arg base_url)"/>
    <!-- Without base_url: the URL the offline backend serves, once it has bound its port. -->
    <param if="$(arg offline_agents)" name="base_url_param" value="/offline_agents/base_url"/>
    <param name="model" value="$(arg model)"/>
    <param name="verify" type="str" value="$(arg verify)"/>
    <param name="patch_library" value="$(arg patch_library)"/>
  </node>

  <node if="$(arg offline_agents)" pkg="prompts_to_pavement" type="offline_agents"
        name="offline_agents" output="screen">
    <param name="agents_config" value="$(arg agents_config)"/>
    <param name="port" value="$(arg offline_port)"/>
  </node>

  <node if="$(arg record)" pkg="rosbag" type="record" name="record"
        args="-o p2p --lz4 /clock /tf /tf_static /odom /scan /cmd_vel_raw /cmd_vel /collision_monitor/intervention /plan /local_plan /footprint /obstacles /tracks /moving_obstacles /map /bt/status /bt/tree /bt/failure /agents/report /sim/collisions /camera/image_raw"/>
</launch>
