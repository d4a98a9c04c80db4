#!/usr/bin/env bash
# Run a command inside the workspace environment: the project's venv, the colcon install tree (if built),
# and the network rule (DDS stays on this machine). Usage: scripts/in_workspace.sh CMD [ARGS...]
set -eo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv="${VENV:-$root/.venv}"
case "$venv" in /*) ;; *) venv="$root/$venv" ;; esac
export VIRTUAL_ENV="$venv"
export PATH="$venv/bin:$PATH"
# The ROS wheels register their packages in the venv's ament index.
export AMENT_PREFIX_PATH="$venv${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}"
export ROS_AUTOMATIC_DISCOVERY_RANGE="${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}"
export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-42}"
export PYTHONUNBUFFERED=1
if [ -f "$root/install/setup.bash" ]; then
  # setup.bash reads unset variables (COLCON_TRACE); it must not run under `set -u`.
  set +u
  # shellcheck disable=SC1091
  source "$root/install/setup.bash"
fi
exec "$@"
