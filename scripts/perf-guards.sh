#!/usr/bin/env bash
# shellcheck disable=SC2046,SC2086,SC2317  # argument lists split on purpose; stop_children runs from a trap
# Throughput guards (issue 13): each acceptance figure as the ivrl-bench command that measures it, with its
# threshold. Not a unit test: run it on an idle machine after `scripts/setup.sh release`, and read the
# medians it prints. Exit status: the number of guards that failed (0: all held).
#
#   scripts/perf-guards.sh            # every guard (about 15 min on 2 cores)
#   scripts/perf-guards.sh --list     # their names
#   scripts/perf-guards.sh dqn ppo    # the guards whose name starts with one of these
#
# Guards on shared cores start `yes > /dev/null` (one busy core) or a second benchmark themselves, and stop
# them on exit or interrupt. Exit status 100: bad usage or no ivrl-bench (not a guard count).
set -uo pipefail
cd "$(dirname "$0")/.." || exit 100
bench=build/release/tools/ivrl-bench
[[ -x $bench ]] || { echo "perf-guards: $bench is missing; run scripts/setup.sh release first" >&2; exit 100; }

failures=0
ran=0
listing=0
selected=()
for arg in "$@"; do
  case $arg in
    --list) listing=1 ;;
    -*) echo "perf-guards: unknown option '$arg'; usage: scripts/perf-guards.sh [--list] [NAME-PREFIX...]" >&2; exit 100 ;;
    *) selected+=("$arg") ;;
  esac
done

children=()
stop_children() {
  local pid
  for pid in "${children[@]}"; do
    pkill -P "$pid" 2> /dev/null  # the ivrl-bench that a background rate_of runs
    kill "$pid" 2> /dev/null
  done
  pkill -TERM -P $$ 2> /dev/null  # and the $(...) subshells: with_busy_core's stops its busy process
}
trap stop_children EXIT
trap 'stop_children; exit 130' INT TERM

matches() {  # NAME: is this guard selected?
  [[ ${#selected[@]} -eq 0 ]] && return 0
  local prefix
  for prefix in "${selected[@]}"; do [[ $1 == "$prefix"* ]] && return 0; done
  return 1
}

wanted() {  # NAME: run this guard now? (with --list: print its name instead)
  matches "$1" || return 1
  if [[ $listing == 1 ]]; then
    echo "$1"
    return 1
  fi
  return 0
}

# The median agent steps/s that an ivrl-bench run prints ("... : 1,234 agent steps/s (median of ...");
# when there is none, ivrl-bench's last lines go to stderr.
rate_of() {
  local output rate
  output=$("$bench" "$@" 2>&1)
  rate=$(sed -n 's/.*[:)] \([0-9,]*\) agent steps\/s.*/\1/p' <<< "$output" | tail -1 | tr -d ,)
  [[ -z $rate ]] && { echo "perf-guards: ivrl-bench $* printed no rate:"; tail -3 <<< "$output"; } >&2
  echo "$rate"
}

report() {  # NAME VALUE THRESHOLD UNIT DETAIL
  ran=$((ran + 1))
  local verdict=PASS
  if [[ -z $2 ]] || ! awk -v v="$2" -v t="$3" 'BEGIN { exit !(v >= t) }'; then
    verdict=FAIL
    failures=$((failures + 1))
  fi
  printf '%s %-22s %10s %s (needs >= %s) %s\n' "$verdict" "$1" "${2:-none}" "$4" "$3" "$5"
}

loop() {  # ALGO PRESET STEPS WARMUP: the end-to-end training-loop arguments
  echo train --algo "$1" --env defend_the_center --preset "$2" --loop-steps "$3" --warmup "$4" --loop-repeats 3
}

guard_rate() {  # NAME THRESHOLD ivrl-bench-args...
  local name=$1 threshold=$2
  shift 2
  wanted "$name" || return 0
  report "$name" "$(rate_of "$@")" "$threshold" "agent steps/s" "($*)"
}

with_busy_core() {  # runs "$@" beside one process that keeps a core busy
  yes > /dev/null &
  local busy=$!
  children+=("$busy")
  # Called in $(...): a subshell, whose children the script's own trap does not know; this one stops it.
  trap 'kill "$busy" 2> /dev/null; exit 130' INT TERM
  "$@"
  trap - INT TERM
  kill "$busy"
  wait "$busy" 2> /dev/null
}

ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (a == "" || b == "" || b == 0) print ""; else printf "%.3f", a / b }'; }

# Tuned DQN family on vector envs, while learning (the warm-up passes learning_starts).
for algo in dqn double-dqn dueling-dqn iv-dqn; do
  guard_rate "dqn-tuned-$algo" 1000 $(loop "$algo" tuned 16000 6000)
done
# The paper's settings (640x480 RGB, one env); IV-DQN past its 10000 steps without updates.
guard_rate paper-iv-dqn 585 $(loop iv-dqn paper 5000 11000)
guard_rate paper-iv-a2c 200 $(loop iv-a2c paper 2000 500)
# Tuned actor-critics.
for algo in ppo iv-ppo; do guard_rate "ac-tuned-$algo" 1100 $(loop "$algo" tuned 20480 2048); done
for algo in a2c iv-a2c; do guard_rate "ac-tuned-$algo" 3000 $(loop "$algo" tuned 20000 2000); done

# Shared cores, default settings.
if [[ $listing == 0 ]] && { matches shared-ppo-busy-core || matches shared-ppo-pair; }; then
  ppo_args=$(loop ppo tuned 20480 2048)
  idle=$(rate_of $ppo_args)
  if matches shared-ppo-busy-core; then
    busy=$(with_busy_core rate_of $ppo_args)
    report shared-ppo-busy-core "$(ratio "$busy" "$idle")" 0.75 "of idle" "(PPO $busy beside a busy core, $idle idle)"
  fi
  if matches shared-ppo-pair; then
    first=$(mktemp)
    rate_of $ppo_args > "$first" &
    children+=("$!")
    second=$(rate_of $ppo_args)
    wait
    a=$(cat "$first")
    rm -f "$first"
    low=$(printf '%s\n%s\n' "$a" "$second" | sort -n | head -1)
    report shared-ppo-pair "$(ratio "$low" "$idle")" 0.45 "of alone" "(two PPO at once: $a and $second, alone $idle)"
  fi
fi
if [[ $listing == 0 ]] && wanted shared-env-threads; then
  env_args="env --env defend_the_center --num-envs 2 --steps 50000 --repeats 5"
  one=$(with_busy_core rate_of $env_args --threads 1)
  two=$(with_busy_core rate_of $env_args --threads 2)
  report shared-env-threads "$(ratio "$two" "$one")" 0.9 "of 1 thread" "(2 envs beside a busy core: 2 threads $two, 1 thread $one)"
fi

if [[ $listing == 1 ]]; then
  for name in shared-ppo-busy-core shared-ppo-pair shared-env-threads; do wanted "$name"; done
  exit 0
fi
if [[ $ran == 0 ]]; then
  echo "perf-guards: no guard matches '${selected[*]}'; see --list" >&2
  exit 100
fi
echo "perf-guards: $failures of $ran failed"
exit "$failures"
