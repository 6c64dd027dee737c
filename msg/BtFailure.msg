# Published by bt_navigator when the root of the running tree returns FAILURE.
Header header
string tree_id
# Path of the deepest node that failed, e.g. "MainTree/NavigateWithReplanning/FollowPath".
string failed_node_path
string reason
geometry_msgs/Pose2D goal
geometry_msgs/Pose2D pose
# The root blackboard, as a JSON object of key -> string value.
string blackboard_json
