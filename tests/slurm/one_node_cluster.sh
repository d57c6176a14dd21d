# A one-node Slurm cluster on this machine for the tests: source it, then
#   cluster_start DIR    munged (as the munge user, socket in /run/munge), slurmctld and
#                        slurmd from DIR/slurm.conf; exports SLURM_CONF; returns 1 (with a
#                        reason in $cluster_why) when it cannot come up
#   cluster_stop         stops every daemon it started, by pid (also safe to call twice)
#   cluster_wait_idle S  waits up to S seconds until no job is queued or running
# Needs root (munged runs as `munge`; SlurmUser=root).
cluster_pids=()
cluster_why=""

cluster_start() {
  local dir=$1 cpus host
  cpus=$(nproc); host=$(hostname -s)
  mkdir -p "$dir"/{state,spool,log,munge} /run/munge
  chmod 0755 "$dir"  # munged (user munge) must reach its own folder in it
  chown munge:munge /run/munge "$dir/munge"; chmod 0755 /run/munge; chmod 0700 "$dir/munge"
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chown munge:munge "$dir/munge/munge.key"; chmod 0400 "$dir/munge/munge.key"
  # A test's own munged; a system one already there would hold the socket.
  if [[ -S /run/munge/munge.socket.2 ]] && pgrep -x munged >/dev/null; then
    cluster_why="a munged is already running here (its socket is /run/munge/munge.socket.2)"; return 1
  fi
  local m="$dir/munge"
  runuser -u munge -- /usr/sbin/munged --key-file="$m/munge.key" --pid-file="$m/munged.pid" \
    --log-file="$m/munged.log" --seed-file="$m/munge.seed" --force 2>"$dir/log/munged.err" \
    || { cluster_why="munged did not start: $(cat "$dir/log/munged.err")"; return 1; }
  for _ in $(seq 50); do [[ -s "$m/munged.pid" ]] && break; sleep 0.1; done
  cluster_pids+=("$(cat "$m/munged.pid")")
  cat >"$dir/slurm.conf" <<CONF
ClusterName=snavtest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmctldPort=6817
SlurmdPort=6818
AuthType=auth/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
SlurmctldTimeout=30
SlurmdTimeout=30
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$dir/slurm.conf"
  /usr/sbin/slurmctld -f "$SLURM_CONF" 2>"$dir/log/slurmctld.err" \
    || { cluster_why="slurmctld did not start: $(tail -3 "$dir/log/slurmctld.log" "$dir/log/slurmctld.err" 2>/dev/null)"; return 1; }
  for _ in $(seq 50); do [[ -s "$dir/slurmctld.pid" ]] && break; sleep 0.1; done
  cluster_pids+=("$(cat "$dir/slurmctld.pid")")
  /usr/sbin/slurmd -f "$SLURM_CONF" 2>"$dir/log/slurmd.err" \
    || { cluster_why="slurmd did not start: $(tail -3 "$dir/log/slurmd.log" "$dir/log/slurmd.err" 2>/dev/null)"; return 1; }
  for _ in $(seq 50); do [[ -s "$dir/slurmd.pid" ]] && break; sleep 0.1; done
  cluster_pids+=("$(cat "$dir/slurmd.pid")")
  for _ in $(seq 100); do  # the node is idle once slurmd has registered
    sinfo -h -o '%T' 2>/dev/null | grep -qx idle && return 0; sleep 0.2
  done
  cluster_why="the node never became idle: $(sinfo -h 2>&1 | head -2; tail -5 "$dir/log/slurmctld.log")"
  return 1
}

cluster_stop() {
  local p
  for p in "${cluster_pids[@]}"; do kill "$p" 2>/dev/null; done
  for p in "${cluster_pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null
  done
  cluster_pids=()
}

cluster_wait_idle() {
  local limit=$1 t=0
  while [[ -n "$(squeue -h 2>/dev/null)" ]]; do
    ((t >= limit * 5)) && return 1
    sleep 0.2; t=$((t+1))
  done
}
