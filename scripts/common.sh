# Shared by the scripts in this folder: system packages, the catkin workspace, the build.
# The workspace lives outside the checkout so that build output never enters git.

P2P_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
P2P_WS=${P2P_WS:-$HOME/p2p_ws}
P2P_JOBS=${P2P_JOBS:-$(nproc)}

# Debian's pyenv-free interpreter and ROS tools must win over anything earlier on PATH.
export PATH=/usr/bin:/bin:$PATH

P2P_APT_PACKAGES=(
  build-essential cmake pkg-config git catkin python3-catkin-pkg
  ros-core-dev libtf2-ros-dev libactionlib-dev libactionlib-msgs-dev
  rosbash python3-rostopic python3-roslaunch python3-rostest python3-rosbag python3-rosservice
  python3-geometry-msgs python3-nav-msgs python3-sensor-msgs python3-visualization-msgs
  python3-actionlib-msgs python3-std-srvs
  ros-move-base-msgs libmove-base-msgs-dev python3-move-base-msgs
  libompl-dev libopencv-dev libeigen3-dev nlohmann-json3-dev libcurl4-openssl-dev
  libtinyxml2-dev libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev
  libcpp-httplib-dev clang libclang-rt-14-dev libzmq3-dev cppzmq-dev
  libsqlite3-dev
)

p2p_log() { printf '\033[1m[p2p]\033[0m %s\n' "$*"; }

# Installs the system packages that are missing; a no-op on a machine that has them all.
p2p_install_packages() {
  local missing=()
  for pkg in "${P2P_APT_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done
  ((${#missing[@]})) || return 0
  p2p_log "installing ${#missing[@]} system packages: ${missing[*]}"
  local sudo=""
  [[ $(id -u) -eq 0 ]] || sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# Creates the workspace (src/prompts_to_pavement -> this checkout) and builds it.
p2p_build() {
  mkdir -p "$P2P_WS/src"
  ln -sfn "$P2P_ROOT" "$P2P_WS/src/prompts_to_pavement"
  [[ -e $P2P_WS/src/CMakeLists.txt ]] || ln -s /usr/share/catkin/cmake/toplevel.cmake "$P2P_WS/src/CMakeLists.txt"
  p2p_log "building in $P2P_WS"
  # Unity builds merge each library's sources into a few translation units: a fresh build
  # parses the heavy headers (ROS, Eigen, OpenCV, OMPL) far fewer times.
  (cd "$P2P_WS" && catkin_make -j"$P2P_JOBS" -DPYTHON_EXECUTABLE=/usr/bin/python3 \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=16 "$@")
}

p2p_source_workspace() {
  set +u
  # shellcheck disable=SC1091
  source "$P2P_WS/devel/setup.bash"
  set -u
}
