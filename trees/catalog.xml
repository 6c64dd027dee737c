<root BTCPP_format="4">
    <TreeNodesModel>
        <Action ID="AlwaysFailure" description="Returns FAILURE."/>
        <Action ID="AlwaysSuccess" description="Returns SUCCESS."/>
        <Control ID="AsyncFallback" description="Fallback that returns RUNNING after each child that failed at once."/>
        <Control ID="AsyncSequence" description="Sequence that returns RUNNING after each child that succeeded at once, so that a reactive parent can interrupt it between children."/>
        <Action ID="BackUp" description="Reverses straight back by backup_dist; fails when something is behind the car or time runs out.">
            <input_port name="backup_dist" type="double" default="0.5" min="0.05" max="20">Distance to reverse, metres.</input_port>
            <input_port name="backup_speed" type="double" default="0.5" min="0.05" max="3">Reversing speed, m/s.</input_port>
            <input_port name="time_allowance" type="double" default="10" min="0.5" max="120">Seconds before the leaf gives up.</input_port>
        </Action>
        <Action ID="ChangeLane" description="Moves the car into lane within distance; the lane policy must allow that lane.">
            <input_port name="lane" type="std::string" default="left">Target lane: a lane id of the road map (e.g. oncoming), or left / right of the current lane.</input_port>
            <input_port name="distance" type="double" default="25" min="8" max="100">Road length over which to complete the change, m.</input_port>
        </Action>
        <Action ID="ClearEntireCostmap" description="Forgets the obstacles the sensors marked in the costmaps (service_name picks one); fresh scans mark them again.">
            <input_port name="service_name" type="std::string" default="">Which costmap: a name containing global_costmap (the planner's) or local_costmap (the controller's), as in Nav2 trees; empty clears both.</input_port>
        </Action>
        <Action ID="ComputePathToPose" description="Plans a path from the car to goal under the current lane policy; fails when no drivable path exists.">
            <input_port name="goal" type="Pose2D">Destination pose "x;y;yaw" (m, m, rad).</input_port>
            <output_port name="path" type="Path" default="{path}">The planned path.</output_port>
            <input_port name="planner_id" type="std::string" default="">Planner to use; empty for the default.</input_port>
            <output_port name="error_code_id" type="int">0 ok, 1 start in collision, 2 goal in collision, 3 goal off the drivable area, 4 no path within budget, 5 unknown planner.</output_port>
            <output_port name="error_msg" type="std::string">Why planning failed.</output_port>
        </Action>
        <Decorator ID="Delay" description="Waits delay_msec before ticking the child.">
            <input_port name="delay_msec" type="unsigned int">Milliseconds to wait before ticking the child</input_port>
        </Decorator>
        <Action ID="DriveOnHeading" description="Drives straight ahead by dist_to_travel; fails when something is in the way or time runs out.">
            <input_port name="dist_to_travel" type="double" default="1" min="0.05" max="200">Distance to drive, metres.</input_port>
            <input_port name="speed" type="double" default="1" min="0.05" max="12">Speed, m/s.</input_port>
            <input_port name="time_allowance" type="double" default="20" min="0.5" max="300">Seconds before the leaf gives up.</input_port>
        </Action>
        <Control ID="Fallback" description="Ticks children in order until one succeeds; fails when all fail."/>
        <Action ID="FollowPath" description="Drives along path to its end; RUNNING while moving, fails when blocked or not progressing.">
            <input_port name="path" type="Path" default="{path}">The path to follow.</input_port>
            <input_port name="controller_id" type="std::string" default="FollowPath">Controller to use; FollowPath is the MPPI controller.</input_port>
        </Action>
        <Decorator ID="ForceFailure" description="Fails whenever the child completes."/>
        <Decorator ID="ForceSuccess" description="Succeeds whenever the child completes."/>
        <Condition ID="GoalReached" description="Succeeds when the car is within goal_tolerance of goal.">
            <input_port name="goal" type="Pose2D" default="{goal}">The goal pose "x;y;yaw".</input_port>
            <input_port name="goal_tolerance" type="double" default="1" min="0.05" max="20">Distance to the goal that counts as reached, m.</input_port>
        </Condition>
        <Condition ID="GoalUpdated" description="Succeeds when goal changed since this node&apos;s previous tick.">
            <input_port name="goal" type="Pose2D" default="{goal}">The goal pose to watch.</input_port>
        </Condition>
        <Control ID="IfThenElse" description="If the first child succeeds runs the second, otherwise the third."/>
        <Decorator ID="Inverter" description="Swaps the child&apos;s SUCCESS and FAILURE."/>
        <Condition ID="IsLaneClear" description="Succeeds when the sensors see nothing in lane from distance_behind to distance_ahead and no tracked object will enter that stretch within time_needed. As the first child of a ReactiveSequence it guards a motion: its FAILURE halts the motion and stops the car (PassObstacle watches its pass lane itself).">
            <input_port name="lane" type="std::string" default="left">A lane id of the road map (e.g. oncoming), or left / right of the current lane.</input_port>
            <input_port name="distance_ahead" type="double" default="40" min="0" max="100">Stretch to check ahead of the car, m.</input_port>
            <input_port name="distance_behind" type="double" default="10" min="0" max="50">Stretch to check behind the car, m.</input_port>
            <input_port name="time_needed" type="double" default="0" min="0" max="60">Seconds the manoeuvre needs the stretch; a tracked object that would enter it sooner makes the lane not clear. 0: distance_ahead at the cruise speed (8 m/s, or the speed limit when lower).</input_port>
        </Condition>
        <Condition ID="IsObstacleAhead" description="Succeeds when the sensors see an obstacle within distance ahead in the car&apos;s path.">
            <input_port name="distance" type="double" default="10" min="0.5" max="50">How far ahead of the front bumper to look, m.</input_port>
        </Condition>
        <Condition ID="IsPathValid" description="Succeeds when the car&apos;s footprint along path is free in the costmap.">
            <input_port name="path" type="Path" default="{path}">The path to check.</input_port>
        </Condition>
        <Condition ID="IsStuck" description="Succeeds when the car has been slower than min_speed for duration seconds.">
            <input_port name="min_speed" type="double" default="0.1" min="0" max="5">Below this speed (m/s) the car is not moving.</input_port>
            <input_port name="duration" type="double" default="3" min="0.1" max="120">Seconds without moving that count as stuck.</input_port>
        </Condition>
        <Decorator ID="KeepRunningUntilFailure" description="Keeps restarting a succeeding child; fails when it fails."/>
        <Control ID="Parallel" description="Ticks all children concurrently; succeeds or fails by thresholds.">
            <input_port name="success_count" type="int" default="-1">Children that must succeed; negative counts from the number of children (-1: all)</input_port>
            <input_port name="failure_count" type="int" default="1">Children that must fail to fail the node; negative counts from the number of children (-1: all)</input_port>
        </Control>
        <Control ID="ParallelAll" description="Ticks all children concurrently until all completed; fails when at least max_failures of them failed.">
            <input_port name="max_failures" type="int" default="1">Failed children that make the node fail; negative counts from the number of children (-1: all)</input_port>
        </Control>
        <Action ID="PassObstacle" description="Passes what blocks the car&apos;s lane through lane (planned, replanned each second as more of it is seen) and returns to the own lane return_gap beyond it; first waits, stopped in its lane, at most wait_timeout for the pass lane to clear.">
            <input_port name="lane" type="std::string" default="overtaking">Lane to pass in: a lane id of the road map (e.g. oncoming), left / right of the current lane, or overtaking: the one beside it toward the oncoming lanes. The lane policy must allow it.</input_port>
            <input_port name="return_gap" type="double" default="20" min="8" max="60">Road length beyond the blockage's far end at which the car is back in its own lane, m.</input_port>
            <input_port name="assumed_length" type="double" default="12" min="0" max="40">Length assumed for the blockage beyond its first return until its far end is seen, m.</input_port>
            <input_port name="look_ahead" type="double" default="60" min="5" max="150">How far ahead the blockage may begin, m.</input_port>
            <input_port name="wait_timeout" type="double" default="60" min="0" max="600">Seconds to wait, stopped, for the pass lane to clear and come into view before failing.</input_port>
            <input_port name="unseen_speed" type="double" default="10" min="0" max="30">Speed assumed for traffic in the pass lane beyond what the sensors see, m/s: the car goes beside the blockage only once it sees the pass lane free as far as such traffic comes during the pass; 0 trusts what is not seen.</input_port>
        </Action>
        <Control ID="PipelineSequence" description="Nav2 pipeline: re-ticks earlier running children while later ones run; succeeds when the last child succeeds."/>
        <Decorator ID="Precondition" description="Ticks the child when the script `if` holds, else returns `else`.">
            <input_port name="if" type="std::string">Condition script that lets the child run, e.g. "x == 1"</input_port>
            <input_port name="else" type="NodeStatus" default="FAILURE" values="IDLE|RUNNING|SUCCESS|FAILURE|SKIPPED">Status returned when the condition does not hold</input_port>
        </Decorator>
        <Action ID="PullOver" description="Allows the shoulder and stops on it distance ahead.">
            <input_port name="distance" type="double" default="20" min="8" max="100">Road length to the stopping point, m.</input_port>
        </Action>
        <Decorator ID="RateController" description="Nav2 rate limiter: ticks the child at most hz times per second.">
            <input_port name="hz" type="double" default="10" min="0.001" max="1000">Maximum rate at which the child is ticked</input_port>
        </Decorator>
        <Control ID="ReactiveFallback" description="Fallback that re-ticks all earlier children on every tick and halts a running child when an earlier one succeeds."/>
        <Control ID="ReactiveSequence" description="Sequence that re-ticks all earlier children on every tick and halts a running child when one of them fails."/>
        <Control ID="RecoveryNode" description="Nav2 recovery: runs the second child when the first fails, then retries the first, up to number_of_retries times.">
            <input_port name="number_of_retries" type="int" default="1" min="0" max="1000">How many times the recovery may run before the node fails</input_port>
        </Control>
        <Decorator ID="Repeat" description="Repeats a succeeding child num_cycles times.">
            <input_port name="num_cycles" type="int" min="-1" max="10000">Successful cycles before succeeding; -1 repeats forever</input_port>
        </Decorator>
        <Action ID="RequestOperator" description="Stops the car and asks a human operator for help with message; stays RUNNING while waiting.">
            <input_port name="message" type="std::string" default="Operator assistance requested.">What the operator is asked to do or look at.</input_port>
        </Action>
        <Decorator ID="RetryUntilSuccessful" description="Retries a failing child up to num_attempts times.">
            <input_port name="num_attempts" type="int" min="-1" max="10000">Attempts before failing; -1 retries forever</input_port>
        </Decorator>
        <Control ID="RoundRobin" description="Nav2 round robin: tries one child per attempt, continuing after the last one tried; succeeds at the first success.">
            <input_port name="wrap_around" type="bool" default="false">Start again at the first child after the last one (false: fail once the last child has been tried)</input_port>
        </Control>
        <Decorator ID="RunOnce" description="Runs the child to completion only once.">
            <input_port name="then_skip" type="bool" default="true">After the first completion return SKIPPED (true) or repeat the first result (false)</input_port>
        </Decorator>
        <Action ID="Script" description="Runs a script that reads and writes blackboard entries.">
            <input_port name="code" type="std::string">Statements to run, e.g. "speed := 2.0; retries += 1"</input_port>
        </Action>
        <Condition ID="ScriptCondition" description="Succeeds when a script expression is true.">
            <input_port name="code" type="std::string">Expression that must be true, e.g. "speed &lt; 3"</input_port>
        </Condition>
        <Control ID="Sequence" description="Ticks children in order; fails at the first failure, succeeds when all succeed; a running child is resumed without re-ticking earlier ones."/>
        <Control ID="SequenceWithMemory" description="Sequence that resumes at the failed child instead of restarting."/>
        <Action ID="SetBlackboard" description="Writes a value into a blackboard entry.">
            <input_port name="value" type="std::string">Value to write; "{key}" copies another entry</input_port>
            <inout_port name="output_key" type="std::string">Name of the entry to write</inout_port>
        </Action>
        <Action ID="SetLanePolicy" description="Sets which lanes the planner and the controller may use.">
            <input_port name="policy" type="LanePolicy" values="keep_lane|allow_oncoming|allow_shoulder">keep_lane: only lanes of our direction; allow_oncoming: also oncoming lanes; allow_shoulder: also the shoulder.</input_port>
        </Action>
        <Action ID="SetSpeedLimit" description="Caps the speed of every later motion at speed (0 removes the cap).">
            <input_port name="speed" type="double" min="0" max="12">Speed cap in m/s; 0 removes the cap.</input_port>
        </Action>
        <Action ID="Sleep" description="Waits msec milliseconds, then succeeds.">
            <input_port name="msec" type="unsigned int">Milliseconds to wait</input_port>
        </Action>
        <Action ID="Stop" description="Cancels any motion and brakes; succeeds once the car stands still."/>
        <Control ID="Switch2" description="Ticks the child whose case_N equals `variable`; the last child is the default.">
            <input_port name="variable" type="std::string">The value compared with the cases</input_port>
            <input_port name="case_1" type="std::string">Value that selects child 1</input_port>
            <input_port name="case_2" type="std::string">Value that selects child 2</input_port>
        </Control>
        <Control ID="Switch3" description="Ticks the child whose case_N equals `variable`; the last child is the default.">
            <input_port name="variable" type="std::string">The value compared with the cases</input_port>
            <input_port name="case_1" type="std::string">Value that selects child 1</input_port>
            <input_port name="case_2" type="std::string">Value that selects child 2</input_port>
            <input_port name="case_3" type="std::string">Value that selects child 3</input_port>
        </Control>
        <Control ID="Switch4" description="Ticks the child whose case_N equals `variable`; the last child is the default.">
            <input_port name="variable" type="std::string">The value compared with the cases</input_port>
            <input_port name="case_1" type="std::string">Value that selects child 1</input_port>
            <input_port name="case_2" type="std::string">Value that selects child 2</input_port>
            <input_port name="case_3" type="std::string">Value that selects child 3</input_port>
            <input_port name="case_4" type="std::string">Value that selects child 4</input_port>
        </Control>
        <Control ID="Switch5" description="Ticks the child whose case_N equals `variable`; the last child is the default.">
            <input_port name="variable" type="std::string">The value compared with the cases</input_port>
            <input_port name="case_1" type="std::string">Value that selects child 1</input_port>
            <input_port name="case_2" type="std::string">Value that selects child 2</input_port>
            <input_port name="case_3" type="std::string">Value that selects child 3</input_port>
            <input_port name="case_4" type="std::string">Value that selects child 4</input_port>
            <input_port name="case_5" type="std::string">Value that selects child 5</input_port>
        </Control>
        <Control ID="Switch6" description="Ticks the child whose case_N equals `variable`; the last child is the default.">
            <input_port name="variable" type="std::string">The value compared with the cases</input_port>
            <input_port name="case_1" type="std::string">Value that selects child 1</input_port>
            <input_port name="case_2" type="std::string">Value that selects child 2</input_port>
            <input_port name="case_3" type="std::string">Value that selects child 3</input_port>
            <input_port name="case_4" type="std::string">Value that selects child 4</input_port>
            <input_port name="case_5" type="std::string">Value that selects child 5</input_port>
            <input_port name="case_6" type="std::string">Value that selects child 6</input_port>
        </Control>
        <Decorator ID="Timeout" description="Halts the child and fails if it runs longer than msec.">
            <input_port name="msec" type="unsigned int">Milliseconds the child may run before it is halted</input_port>
        </Decorator>
        <Control ID="TryCatch" description="Runs all children but the last as a Sequence; when one fails, runs the last child (the catch block) and fails.">
            <input_port name="catch_on_halt" type="bool" default="false">Run the catch block when the node is halted during the try block</input_port>
        </Control>
        <Action ID="Wait" description="Keeps the car stopped for wait_duration seconds.">
            <input_port name="wait_duration" type="double" default="1" min="0" max="600">Seconds to wait, stopped.</input_port>
        </Action>
        <Control ID="WhileDoElse" description="Re-checks the first child every tick; runs the second while it succeeds, otherwise the third."/>
    </TreeNodesModel>
</root>
