# Source this file (`. ./env.sh`) for a shell with the project venv (a ROS 2 Jazzy
# prefix built from PyPI wheels) and the colcon-built packages active.
# Run `make build` first.
_on_root="$(cd "$(dirname "${BASH_SOURCE[0]:-$0}")" && pwd)"
_on_venv="$_on_root/.venv"
if [ ! -x "$_on_venv/bin/python" ]; then
    echo "env.sh: $_on_venv is missing; run 'make build' first" >&2
    return 1 2>/dev/null || exit 1
fi
# shellcheck disable=SC1091
. "$_on_venv/bin/activate"
export AMENT_PREFIX_PATH="$_on_venv${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}"
export CMAKE_PREFIX_PATH="$_on_venv${CMAKE_PREFIX_PATH:+:$CMAKE_PREFIX_PATH}"
# What ros_wheels_bootstrapper's .pth would otherwise do by re-executing every
# Python process once: put the wheels' shared libraries on LD_LIBRARY_PATH.
_on_libs="$_on_venv/lib"
for _on_d in "$_on_venv"/lib/python3.11/site-packages/ros_*.libs; do
    [ -d "$_on_d" ] && _on_libs="$_on_libs:$_on_d"
done
export LD_LIBRARY_PATH="$_on_libs${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
export _ROS_WHEELS_BOOTSTRAP_COMPLETE=1
export RMW_IMPLEMENTATION="${RMW_IMPLEMENTATION:-rmw_fastrtps_cpp}"
if [ -f "$_on_root/install/local_setup.bash" ] && [ -n "${BASH_VERSION:-}" ]; then
    # shellcheck disable=SC1091
    . "$_on_root/install/local_setup.bash"
elif [ -f "$_on_root/install/local_setup.sh" ]; then
    COLCON_CURRENT_PREFIX="$_on_root/install" . "$_on_root/install/local_setup.sh"
fi
unset _on_root _on_venv _on_libs _on_d
