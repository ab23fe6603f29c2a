# Source this file (bash) to get the skijump environment: the venv, the built interface package,
# the project's Python sources, Fast DDS as RMW and discovery on the local host unless the caller
# already chose otherwise. ./skijump and the Makefile do this for you.
_skijump_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ ! -f "$_skijump_root/ros2_ws/install/setup.bash" ]; then
  echo "skijump: environment not set up; run setup/bootstrap.sh (or make run / make test)" >&2
  return 1 2>/dev/null || exit 1
fi
export VIRTUAL_ENV="$_skijump_root/.venv"
export PATH="$VIRTUAL_ENV/bin:$PATH"
export AMENT_PREFIX_PATH="$VIRTUAL_ENV${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}"
# shellcheck disable=SC1091
COLCON_TRACE= source "$_skijump_root/ros2_ws/install/setup.bash"
export PYTHONPATH="$_skijump_root/src${PYTHONPATH:+:$PYTHONPATH}"
export PYTHONNOUSERSITE=1
export RMW_IMPLEMENTATION="${RMW_IMPLEMENTATION:-rmw_fastrtps_cpp}"
export ROS_AUTOMATIC_DISCOVERY_RANGE="${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}"
export SKIJUMP_ROOT="$_skijump_root"
unset _skijump_root
