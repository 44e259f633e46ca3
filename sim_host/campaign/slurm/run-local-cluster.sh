#!/usr/bin/env bash
# A dpc_campaign campaign on a real Slurm cluster of one node, this machine: starts munged,
# slurmctld and slurmd (Debian's munge and slurm-wlm) with their own key, configuration,
# state and ports in a temporary folder, submits the campaign as a job array of
# campaign-array.sbatch (one shard per task), merges the shards and checks that the merged
# files equal a single-machine run of the same campaign bit for bit. Nothing of the system's
# configuration is changed; every daemon started here is stopped at the end.
set -euo pipefail

usage() {
  cat <<'EOF'
usage: run-local-cluster.sh BUILD_DIR OUT_DIR [--runs N] [--shards N] [--seed S]
                            [--study FILE] [--timeout SECONDS]

Runs the campaign of BUILD_DIR/sim_host/dpc_campaign as a Slurm job array on a one-node
cluster started here (root, or a user who may run slurmd), then `dpc_campaign merge`, then
the same campaign on this machine alone, and compares every merged file with the single
run's (cmp). Writes OUT_DIR/shards/I/ (the tasks' runs), OUT_DIR/logs/ (the tasks' output),
OUT_DIR/merged/ and OUT_DIR/single/.

  --runs N          runs of the campaign (default 1000)
  --shards N        array tasks, one shard each (default 4)
  --seed S          campaign seed (default 1)
  --study FILE      the study file the runs perturb (default: dpc_campaign's, the paper study)
  --timeout SECONDS how long the array may take before the run fails (default 1800)

Exit status: 0 the merged campaign equals the single run; 1 a daemon did not start, a task
failed, the wait timed out or a file differs; 2 bad command line.
EOF
}

die_usage() { echo "run-local-cluster: error: $*" >&2; exit 2; }
say() { echo "run-local-cluster: $* (t = ${SECONDS} s)" >&2; }

positional=() runs=1000 shards=4 seed=1 study="" timeout_s=1800
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --runs|--shards|--seed|--timeout)
      [ $# -ge 2 ] && [[ "$2" =~ ^[0-9]+$ ]] || die_usage "$1 needs a non-negative integer"
      case "$1" in --runs) runs=$2 ;; --shards) shards=$2 ;; --seed) seed=$2 ;; --timeout) timeout_s=$2 ;; esac
      shift 2 ;;
    --study) [ $# -ge 2 ] || die_usage "--study needs a file"; study=$2; shift 2 ;;
    -*) die_usage "unknown option '$1' (see --help)" ;;
    *) positional+=("$1"); shift ;;
  esac
done
[ ${#positional[@]} -eq 2 ] || die_usage "needs BUILD_DIR and OUT_DIR (see --help)"
[ "${shards}" -ge 1 ] && [ "${runs}" -ge "${shards}" ] || die_usage "needs 1 <= --shards <= --runs (got ${shards} shards, ${runs} runs)"
[ "${timeout_s}" -ge 1 ] || die_usage "--timeout must be at least 1 s"
here=$(cd "$(dirname "$0")" && pwd)
exe=$(cd "${positional[0]}" 2>/dev/null && pwd)/sim_host/dpc_campaign
[ -x "${exe}" ] || die_usage "no dpc_campaign in ${positional[0]}/sim_host (build it: cmake --build --preset host --target dpc_campaign)"
mkdir -p "${positional[1]}"
out=$(cd "${positional[1]}" && pwd)
campaign=(--runs "${runs}" --seed "${seed}")
if [ -n "${study}" ]; then
  [ -r "${study}" ] || die_usage "cannot read the study file ${study}"
  campaign+=(--config "$(cd "$(dirname "${study}")" && pwd)/$(basename "${study}")")
fi
export PATH=${PATH}:/usr/sbin   # the daemons, for a user whose PATH lacks it
for tool in munged mungekey munge unmunge slurmctld slurmd sbatch squeue scontrol sinfo scancel; do
  command -v "${tool}" >/dev/null ||
    { echo "run-local-cluster: error: ${tool} not found; install munge and slurm-wlm (toolchains/install-deps.sh)" >&2; exit 1; }
done

cluster=$(mktemp -d "${TMPDIR:-/tmp}/dpc-slurm.XXXXXX")
mkdir -p "${cluster}"/{munge,etc,state,spool,log}
chmod 711 "${cluster}" "${cluster}/munge"   # munged wants its socket's path searchable by all
daemons=()   # "name pid", in start order
job=""
failed=1

# Stops what this script started, newest first, by process id: the array's tasks through
# Slurm while slurmctld still runs, then slurmd, slurmctld and munged.
cleanup() {
  trap - EXIT INT TERM
  if [ -n "${job}" ] && [ "${failed}" -ne 0 ]; then
    scancel "${job}" 2>/dev/null || true
    for _ in $(seq 20); do
      [ -z "$(squeue -h -j "${job}" 2>/dev/null)" ] && break
      sleep 0.5
    done
  fi
  local i name pid
  for ((i = ${#daemons[@]} - 1; i >= 0; i--)); do
    read -r name pid <<<"${daemons[i]}"
    kill -TERM "${pid}" 2>/dev/null || continue
    for _ in $(seq 50); do kill -0 "${pid}" 2>/dev/null || break; sleep 0.2; done
    if kill -0 "${pid}" 2>/dev/null; then
      echo "run-local-cluster: ${name} (pid ${pid}) ignored SIGTERM for 10 s; killing it" >&2
      kill -KILL "${pid}" 2>/dev/null || true
    fi
    wait "${pid}" 2>/dev/null || true
  done
  if [ "${failed}" -eq 0 ]; then
    rm -rf "${cluster}"
  else
    echo "run-local-cluster: the cluster's configuration and logs are kept in ${cluster}" >&2
  fi
}
trap cleanup EXIT
trap 'echo "run-local-cluster: interrupted" >&2; exit 1' INT TERM

fail() { echo "run-local-cluster: FAILED: $*" >&2; exit 1; }
show_log() {  # the last lines of a daemon's logs, for the reason it stopped
  local f
  for f in "$@"; do
    [ -s "${f}" ] && { echo "--- last lines of ${f}:" >&2; tail -n 15 "${f}" >&2; }
  done
  return 0
}
daemon_failed() {  # name, why, logs...
  local name=$1 why=$2
  shift 2
  echo "run-local-cluster: FAILED: ${name} ${why}" >&2
  show_log "$@"
  exit 1
}
# Starts a daemon in the foreground of a background job, so that its pid is known here.
start_daemon() {  # name, command...
  local name=$1
  shift
  "$@" >"${cluster}/log/${name}.stderr" 2>&1 &
  daemons+=("${name} $!")
}
pid_of() {
  local d
  for d in "${daemons[@]}"; do
    if [ "${d%% *}" = "$1" ]; then echo "${d#* }"; fi
  done
}
# Waits until a quiet check passes, with the daemon still alive, for at most 30 s.
wait_ready() {  # name, log, check command...
  local name=$1 log=$2
  shift 2
  local pid
  pid=$(pid_of "${name}")
  for _ in $(seq 60); do
    if ! kill -0 "${pid}" 2>/dev/null; then
      local status=0
      wait "${pid}" || status=$?
      daemon_failed "${name}" "exited with status ${status} while starting" "${log}" "${cluster}/log/${name}.stderr"
    fi
    "$@" && { say "${name} is up (pid ${pid})"; return 0; }
    sleep 0.5
  done
  daemon_failed "${name}" "did not become ready in 30 s ($*)" "${log}" "${cluster}/log/${name}.stderr"
}
free_port() {
  /usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

# munged, with its own key and socket
socket=${cluster}/munge/munge.socket
mungekey --create --keyfile="${cluster}/munge/munge.key" 2>"${cluster}/log/mungekey.stderr" ||
  daemon_failed mungekey "could not create the key" "${cluster}/log/mungekey.stderr"
start_daemon munged munged --foreground --socket="${socket}" --key-file="${cluster}/munge/munge.key" \
  --pid-file="${cluster}/munge/munged.pid" --seed-file="${cluster}/munge/munged.seed" \
  --log-file="${cluster}/log/munged.log"
wait_ready munged "${cluster}/log/munged.log" bash -c "munge --socket='${socket}' -n 2>/dev/null | unmunge --socket='${socket}' >/dev/null 2>&1"

# slurmctld and slurmd on ports of their own, on localhost only
node=dpcnode
cpus=$(nproc)
ctld_port=$(free_port)
slurmd_port=$(free_port)
while [ "${slurmd_port}" = "${ctld_port}" ]; do slurmd_port=$(free_port); done
export SLURM_CONF=${cluster}/etc/slurm.conf
cat >"${SLURM_CONF}" <<EOF
ClusterName=dpclocal
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=${ctld_port}
SlurmdPort=${slurmd_port}
CommunicationParameters=NoCtldInAddrAny,NoInAddrAny
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=${socket}
StateSaveLocation=${cluster}/state
SlurmdSpoolDir=${cluster}/spool
SlurmctldPidFile=${cluster}/slurmctld.pid
SlurmdPidFile=${cluster}/slurmd.pid
SlurmctldLogFile=${cluster}/log/slurmctld.log
SlurmdLogFile=${cluster}/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/builtin
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
InactiveLimit=0
KillWait=5
MinJobAge=600
SlurmdParameters=config_overrides
NodeName=${node} NodeAddr=127.0.0.1 CPUs=${cpus} State=UNKNOWN
PartitionName=local Nodes=${node} Default=YES MaxTime=INFINITE State=UP
EOF
start_daemon slurmctld slurmctld -D -i -f "${SLURM_CONF}"
wait_ready slurmctld "${cluster}/log/slurmctld.log" bash -c 'scontrol ping 2>/dev/null | grep -q "is UP"'
start_daemon slurmd slurmd -D -N "${node}" -f "${SLURM_CONF}"
node_idle() {
  local state
  state=$(sinfo -h -n "${node}" -o %T 2>/dev/null)
  case "${state}" in
    idle) return 0 ;;
    drain*|down*|fail*|inval*)
      daemon_failed slurmd "registered, but the node is ${state}: $(scontrol show node "${node}" | grep -o 'Reason=.*')" \
        "${cluster}/log/slurmd.log" "${cluster}/log/slurmctld.log" ;;
  esac
  return 1
}
wait_ready slurmd "${cluster}/log/slurmd.log" node_idle

# Submits campaign-array.sbatch as the array ARRAY writing into SHARDS_DIR, the tasks'
# output into OUT_DIR/logs/NAME-I.out, and sets job.
submit() {  # name, array, shards_dir, sbatch options...
  local name=$1 array=$2 dir=$3
  shift 3
  job=$(sbatch --parsable --array="${array}" --chdir="${out}" --output="${out}/logs/${name}-%a.out" "$@" \
    "${here}/campaign-array.sbatch" "${exe}" "${dir}" "${campaign[@]}") ||
    fail "sbatch refused the array ${array} (${name}): see above"
  say "submitted job ${job} (${name}): array ${array}"
}
# Waits until every task of job has COMPLETED. Any other end state is a failure. A finished
# task's record leaves slurmctld MinJobAge after its end, so a completion is remembered once seen.
bad_states="FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY|BOOT_FAIL|DEADLINE|PREEMPTED|SPECIAL_EXIT|REVOKED"
wait_for() {  # name, task count
  local name=$1 total=$2 start=${SECONDS} last_line="" last_shown=0 states task state running f line
  local -a failures
  local -A completed=()
  while :; do
    states=$(squeue -h -r -t all -j "${job}" -o "%i %T" 2>&1) || fail "squeue could not query job ${job}: ${states}"
    running=0 failures=()
    while read -r task state; do
      case "${state}" in
        COMPLETED) completed[${task}]=1 ;;
        RUNNING|COMPLETING) running=$((running + 1)) ;;
      esac
      [[ "${state}" =~ ^(${bad_states})$ ]] && failures+=("${task} ${state}")
    done <<<"${states}"
    if [ ${#failures[@]} -gt 0 ]; then
      for f in "${failures[@]}"; do
        read -r task state <<<"${f}"
        echo "run-local-cluster: task ${task} ended ${state}, $(scontrol show job "${task}" 2>/dev/null | grep -o ' ExitCode=[0-9:]*' | tr -d ' ');" \
          "the last lines of its output ${out}/logs/${name}-${task#*_}.out:" >&2
        tail -n 10 "${out}/logs/${name}-${task#*_}.out" >&2 2>/dev/null ||
          { echo "  (none: the task did not start)" >&2; show_log "${cluster}/log/slurmd.log"; }
      done
      fail "${#failures[@]} of the ${total} tasks of job ${job} (${name}) did not complete"
    fi
    line="job ${job} (${name}): ${#completed[@]}/${total} tasks done, ${running} running"
    if [ "${line}" != "${last_line}" ] || [ $((SECONDS - last_shown)) -ge 10 ]; then
      say "${line}, $((SECONDS - start)) s in the queue"
      last_line=${line} last_shown=${SECONDS}
    fi
    [ "${#completed[@]}" -eq "${total}" ] && return 0
    [ $((SECONDS - start)) -lt "${timeout_s}" ] ||
      fail "job ${job} (${name}) did not finish in ${timeout_s} s (${#completed[@]}/${total} tasks done; --timeout raises the limit)"
    sleep 1
  done
}

rm -rf "${out}/shards" "${out}/rerun" "${out}/logs" "${out}/merged" "${out}/single"
mkdir -p "${out}/shards" "${out}/logs"
# the campaign as a job array, one shard per task
submit shard "0-$((shards - 1))" "${out}/shards"
wait_for shard "${shards}"
# a failed task as a user reruns it: alone, the shard count given
last=$((shards - 1))
submit rerun "${last}" "${out}/rerun" --export=ALL,DPC_CAMPAIGN_SHARDS="${shards}"
wait_for rerun 1
cmp "${out}/shards/${last}/runs.csv" "${out}/rerun/${last}/runs.csv" >&2 ||
  fail "task ${last} rerun alone (DPC_CAMPAIGN_SHARDS=${shards}) wrote another runs.csv than in the array"

shard_dirs=()
for ((i = 0; i < shards; i++)); do shard_dirs+=("${out}/shards/${i}"); done
say "merging ${shards} shards"
"${exe}" merge --out "${out}/merged" "${shard_dirs[@]}" >"${out}/logs/merge.out" 2>&1 ||
  { cat "${out}/logs/merge.out" >&2; fail "dpc_campaign merge failed"; }
say "the same campaign on this machine alone"
"${exe}" "${campaign[@]}" --out "${out}/single" >"${out}/logs/single.out" 2>&1 ||
  { cat "${out}/logs/single.out" >&2; fail "the single-machine run failed"; }

# Every file either run wrote, byte for byte
differ=()
for f in $( (cd "${out}/single" && ls; cd "${out}/merged" && ls) | sort -u); do
  if [ ! -f "${out}/single/${f}" ] || [ ! -f "${out}/merged/${f}" ]; then
    differ+=("${f} (only in $([ -f "${out}/single/${f}" ] && echo single || echo merged))")
  elif ! cmp -s "${out}/single/${f}" "${out}/merged/${f}"; then
    differ+=("${f} ($(cmp "${out}/single/${f}" "${out}/merged/${f}" 2>&1 | sed 's/^.*differ: //'))")
  fi
done
[ ${#differ[@]} -eq 0 ] ||
  fail "the merged campaign differs from the single run: $(printf '%s; ' "${differ[@]}")compare ${out}/merged with ${out}/single"
failed=0
echo "run-local-cluster: ${shards} Slurm tasks, ${runs} runs: the merged $(cd "${out}/merged" && ls | tr '\n' ' ')equal the single run's bit for bit (${out}/merged/campaign.md)"
