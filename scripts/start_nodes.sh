#!/usr/bin/env bash
# Start sim_node, learner_node and selector_node (and, with --experiment, experiment_node: runs as a ROS 2 action)
# as separate processes (ros2-run style), as managed nodes with lifecycle_manager bringing them up in order (task
# node, learner, selector, experiment), wait until the graph is active (musel-graph wait: /musel/graph_state),
# and stop exactly the processes started here (by PID) on exit, Ctrl-C or TERM. Each executable comes from
# `ros2 run musel_ros` (a ros2 CLI and a sourced colcon install), else the ament index, else this venv
# (musel_ros.ros.executables decides and the start line says which).
#
#   scripts/start_nodes.sh [options] [-- COMMAND ...]
#
# With a COMMAND, it runs with the graph up and the graph stops when it ends (its exit status is returned);
# without one, the graph runs until Ctrl-C.
#   --domain-id N|auto     ROS_DOMAIN_ID for the graph and COMMAND (auto: an id of 10..99 with no process on it on
#                          this machine, musel_ros.ros.domains, tried from one drawn from this PID on)
#   --params-file FILE     ROS parameters file passed to every node (--ros-args --params-file FILE)
#   --sims N               start N sim nodes: /musel/sim, /musel/sim_1, ... (musel-run --sims N spreads each
#                          iteration's k pushes over them)
#   --sim-args "ARGS"      extra --ros-args for every sim_node (e.g. "-p task:=two_sphere")
#   --learner-args "ARGS"  extra --ros-args for learner_node
#   --selector-args "ARGS" extra --ros-args for selector_node
#   --experiment           also start experiment_node: /musel/run_experiment, a run as an action (docs/ROS2.md)
#   --experiment-args "ARGS" extra --ros-args for experiment_node (e.g. "-p runs_dir:=/data/runs")
#   --only NAMES           start only these nodes (comma-separated: sim,learner,selector,experiment)
#   --wait-timeout S       seconds to wait for the graph to be active (default 60)
#   --unmanaged            no lifecycle manager: each node brings itself up (autostart) and the wait is for the
#                          services
#   --log-dir DIR          node logs (default: a temporary folder, printed)
#   --supervise N          restart a node that exits, up to N times per node (musel-run reconnects and goes on)
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BIN=${MUSEL_VENV:-$ROOT/.venv}/bin
domain="" params="" sim_args="" learner_args="" selector_args="" experiment_args="" only="sim,learner,selector"
wait_timeout=60 managed=1
log_dir="" supervise=0 sims=1
die() { echo "start_nodes: $*" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --domain-id) domain=${2:?}; shift 2 ;;
    --params-file) params=${2:?}; [ -f "$params" ] || die "no parameters file at $params"; shift 2 ;;
    --sims) sims=${2:?}; [[ "$sims" =~ ^[1-9][0-9]*$ ]] || die "--sims takes a count >= 1"; shift 2 ;;
    --sim-args) sim_args=${2:?}; shift 2 ;;
    --learner-args) learner_args=${2:?}; shift 2 ;;
    --selector-args) selector_args=${2:?}; shift 2 ;;
    --experiment) only="$only,experiment"; shift ;;
    --experiment-args) experiment_args=${2:?}; shift 2 ;;
    --only) only=${2:?}; shift 2 ;;
    --wait-timeout) wait_timeout=${2:?}; shift 2 ;;
    --unmanaged) managed=0; shift ;;
    --log-dir) log_dir=${2:?}; shift 2 ;;
    --supervise) supervise=${2:?}; [[ "$supervise" =~ ^[0-9]+$ ]] || die "--supervise takes a count"; shift 2 ;;
    --) shift; break ;;
    -h|--help) sed -n '2,29p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) die "unknown option $1 (see --help)" ;;
  esac
done
[ -x "$BIN/sim_node" ] || die "no project venv at $BIN: run 'make setup' first"
if [ "$domain" = auto ]; then
  domain=$("$BIN/python" -m musel_ros.ros.domains --from 10 --to 99 --start $(( 10 + $$ % 90 ))) || exit 1
  echo "start_nodes: --domain-id auto: $domain, a domain no process on this machine is on" >&2
fi
if [ -n "$domain" ]; then
  [[ "$domain" =~ ^[0-9]+$ ]] && [ "$domain" -le 232 ] || die "--domain-id must be 0..232 or auto, got $domain"
  export ROS_DOMAIN_ID=$domain
fi
export ROS_AUTOMATIC_DISCOVERY_RANGE=${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}
log_dir=${log_dir:-$(mktemp -d -t musel-nodes-XXXX)}
mkdir -p "$log_dir"

pids=()
stop() {
  trap - EXIT INT TERM
  if [ -n "${supervisor:-}" ]; then
    kill "$supervisor" 2>/dev/null || true
    wait "$supervisor" 2>/dev/null || true
  fi
  # Restarted nodes have new PIDs: the pid files hold the current ones.
  local name
  pids=()
  for name in "${names[@]}"; do [ -f "$log_dir/$name.pid" ] && pids+=("$(cat "$log_dir/$name.pid")"); done
  if [ ${#pids[@]} -gt 0 ]; then
    kill -INT "${pids[@]}" 2>/dev/null || true
    for pid in "${pids[@]}"; do
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -KILL "$pid" 2>/dev/null || true
    done
    echo "start_nodes: stopped ${pids[*]}" >&2
  fi
}
trap 'stop; exit 130' INT TERM
trap stop EXIT

nodes=() names=() executables=() extras=()
declare -A params_of=()  # key -> its own parameters file (the extra sims: the file's /musel/sim section renamed)
launch() {  # key (log and pid file name), executable, extra args: start the node, print its PID
  local key=$1 executable=$2 extra=$3 args=(--ros-args) file=${params_of[$1]:-$params}
  [ -n "$file" ] && args+=(--params-file "$file")
  [ "$managed" = 1 ] && [ "$key" != lifecycle_manager ] && args+=(-p autostart:=false)
  # shellcheck disable=SC2206
  [ -n "$extra" ] && args+=($extra)
  local command
  mapfile -t command < <("$BIN/python" -m musel_ros.ros.executables "$executable" 2>>"$log_dir/$key.log")
  [ ${#command[@]} -gt 0 ] || die "cannot resolve the executable $executable (log: $log_dir/$key.log)"
  "${command[@]}" "${args[@]}" >>"$log_dir/$key.log" 2>&1 &
  echo $!
}
start() {  # key, executable, extra args, graph node name (musel_ros.names)
  local pid
  pid=$(launch "$1" "$2" "$3")
  pids+=("$pid") names+=("$1") executables+=("$2") extras+=("$3") nodes+=("$4")
  echo "$pid" >"$log_dir/$1.pid"
  echo "start_nodes: $1 pid $pid, $(grep -m1 "^$2: from " "$log_dir/$1.log" | sed "s/^$2: //") (log $log_dir/$1.log, pid file $log_dir/$1.pid)" >&2
}
supervise_nodes() {  # restart nodes that exit, up to $supervise times each; the pid files follow
  local current=("${pids[@]}") restarts=()
  for i in "${!current[@]}"; do restarts[i]=0; done
  while sleep 0.5; do
    for i in "${!current[@]}"; do
      kill -0 "${current[i]}" 2>/dev/null && continue
      if [ "${restarts[i]}" -ge "$supervise" ]; then continue; fi
      restarts[i]=$(( restarts[i] + 1 ))
      current[i]=$(launch "${names[i]}" "${executables[i]}" "${extras[i]}")
      echo "${current[i]}" >"$log_dir/${names[i]}.pid"
      echo "start_nodes: ${names[i]} exited; restarted as pid ${current[i]} (${restarts[i]} of $supervise)" >&2
    done
  done
}
if [[ ",$only," == *",sim,"* ]]; then
  start sim_node sim_node "$sim_args" sim
  for (( i = 1; i < sims; i++ )); do  # the same executable under the node name sim_<i> (musel_ros.names.sim_node)
    if [ -n "$params" ]; then
      params_of[sim_node_$i]=$log_dir/sim_$i.params.yaml
      "$BIN/python" -m musel_ros.ros.params_file "$params" --from /musel/sim --to "/musel/sim_$i" \
        >"${params_of[sim_node_$i]}" || die "cannot read $params"
    fi
    start "sim_node_$i" sim_node "$sim_args -r __node:=sim_$i" "sim_$i"
  done
fi
[[ ",$only," == *",learner,"* ]] && start learner_node learner_node "$learner_args" learner
[[ ",$only," == *",selector,"* ]] && start selector_node selector_node "$selector_args" selector
[[ ",$only," == *",experiment,"* ]] && start experiment_node experiment_node "$experiment_args" experiment
[ ${#pids[@]} -gt 0 ] || die "--only names none of sim, learner, selector, experiment"

if [ "$managed" = 1 ]; then  # the manager brings the nodes up in the order started; ready = the graph is active
  managed_nodes=$(IFS=,; echo "${nodes[*]}") seconds=$wait_timeout
  [[ "$seconds" == *.* ]] || seconds=$seconds.0  # a double parameter
  start lifecycle_manager lifecycle_manager "-p node_names:=[$managed_nodes] -p wait_timeout:=$seconds" \
    lifecycle_manager
  ready=("$BIN/musel-graph" wait --timeout "$wait_timeout")
else  # ready = every started node's services are visible (each node serves once it brought itself up)
  ready=("$BIN/python" -m musel_ros.ros.wait_for_services --timeout "$wait_timeout" --nodes "${nodes[@]}")
fi
if ! "${ready[@]}" 2>>"$log_dir/ready.log"; then
  tail -n 20 "$log_dir/ready.log" >&2
  for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null || echo "start_nodes: pid $pid exited early" >&2; done
  echo "start_nodes: logs in $log_dir" >&2
  exit 1
fi
echo "start_nodes: graph ready in ROS_DOMAIN_ID=${ROS_DOMAIN_ID:-0}$([ "$managed" = 1 ] && echo \
  ', managed: /musel/graph_state active')" >&2
supervisor=""
if [ "$supervise" -gt 0 ]; then
  supervise_nodes &
  supervisor=$!
fi

if [ $# -gt 0 ]; then
  set +e
  "$@"
  status=$?
  set -e
  exit $status
fi
if [ -n "$supervisor" ]; then
  wait "$supervisor"
else  # the nodes are not this shell's jobs (launch runs in a command substitution): poll them
  while sleep 0.5; do
    for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null || break 2; done
  done
fi
echo "start_nodes: a node exited; see $log_dir" >&2
exit 1
