<launch>
  <!-- The scenario world alone: sim node (+ rviz on request). Drive it with /cmd_vel
       (geometry_msgs/TwistStamped). -->
  <arg name="scenario" default="fire_truck_blockage" doc="name of a file in config/scenarios/"/>
  <arg name="scenario_file" default="$(find prompts_to_pavement)/config/scenarios/$(arg scenario).yaml"/>
  <arg name="use_sim_time" default="true"/>
  <arg name="real_time_factor" default="1.0" doc="sim seconds per wall second (at most, in lockstep)"/>
  <arg name="lockstep" default="true"
       doc="each sim step waits for the nodes that report on /sim/step_report; false: real time"/>
  <arg name="lockstep_wait_for" default="" doc="nodes the first step waits for, e.g. /bt_navigator"/>
  <arg name="lockstep_timeout" default="10.0"
       doc="wall seconds a step waits for a node that has not reported meanwhile before it
            steps without it (a node that hangs or is gone); a node that works longer reports
            every second meanwhile (the trigger, while the agents and the verification work)"/>
  <arg name="rviz" default="false"/>

  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <param name="/lockstep" value="$(arg lockstep)"/>

  <node pkg="prompts_to_pavement" type="sim" name="sim" output="screen" required="true">
    <param name="scenario" value="$(arg scenario_file)"/>
    <param name="vehicle" value="$(find prompts_to_pavement)/config/vehicle.yaml"/>
    <!-- its sensing_noise: the LiDAR and localisation noise the stack is given -->
    <param name="perception" value="$(find prompts_to_pavement)/config/perception.yaml"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="lockstep_wait_for" value="$(arg lockstep_wait_for)"/>
    <param name="lockstep_timeout" value="$(arg lockstep_timeout)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find prompts_to_pavement)/config/p2p.rviz"/>
</launch>
