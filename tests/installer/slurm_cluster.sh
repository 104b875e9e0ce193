# Sourced by test_slurm.sh: a real single-node Slurm cluster on loopback, started here and
# stopped by the pids it started. Needs root (slurmd, munged as the munge user) and the Debian
# packages munge, slurmctld, slurmd, slurm-client (installer/setup.sh installs them).
#   cluster_start DIR   munged on a private socket, slurmctld -D and slurmd -D with DIR/slurm.conf
#   cluster_stop        stops what cluster_start started (also from the EXIT trap)
# Exports SLURM_CONF for sbatch, squeue, scontrol.

cluster_pids=()

cluster_fail() {
  echo "slurm cluster: $*" >&2
  for f in "$cluster_dir"/log/*; do
    [ -f "$f" ] && { echo "--- $f" >&2; tail -n 20 "$f" >&2; }
  done
  exit 1
}

# A TCP port on 127.0.0.1 that nothing listens on.
cluster_free_port() {
  local p
  for _ in $(seq 1 200); do
    p=$((20000 + RANDOM % 30000))
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; then
      echo "$p"
      return 0
    fi
  done
  return 1
}

cluster_start() {
  cluster_dir="$1"
  [ "$(id -u)" -eq 0 ] || cluster_fail "must run as root (slurmd and munged need it); id -u is $(id -u)"
  local b
  for b in munged slurmctld slurmd sbatch squeue scontrol runuser; do
    command -v "$b" >/dev/null 2>&1 || [ -x "/usr/sbin/$b" ] ||
      cluster_fail "$b not found: run installer/setup.sh (munge, slurmctld, slurmd, slurm-client)"
  done
  getent passwd munge >/dev/null || cluster_fail "no munge user: install the munge package"
  export PATH="$PATH:/usr/sbin"
  mkdir -p "$cluster_dir"
  chmod 755 "$cluster_dir"
  mkdir -p "$cluster_dir/munge" "$cluster_dir/state" "$cluster_dir/spool" "$cluster_dir/log"
  # munged: its own key and socket here, so a system munged (or another test) is not disturbed.
  dd if=/dev/urandom of="$cluster_dir/munge/munge.key" bs=1024 count=1 status=none
  chown -R munge:munge "$cluster_dir/munge"
  chmod 755 "$cluster_dir/munge"
  chmod 400 "$cluster_dir/munge/munge.key"
  local sock="$cluster_dir/munge/munge.socket"
  runuser -u munge -- munged --socket="$sock" --key-file="$cluster_dir/munge/munge.key" \
    --pid-file="$cluster_dir/munge/munged.pid" --log-file="$cluster_dir/munge/munged.log" \
    --seed-file="$cluster_dir/munge/munged.seed" ||
    cluster_fail "munged did not start: $(tail -n 3 "$cluster_dir/munge/munged.log" 2>/dev/null)"
  cluster_pids+=("$(cat "$cluster_dir/munge/munged.pid")")

  local host ctld_port d_port
  host="$(hostname -s)"
  ctld_port="$(cluster_free_port)" || cluster_fail "no free port"
  d_port="$(cluster_free_port)" || cluster_fail "no free port"
  cat > "$cluster_dir/slurm.conf" <<CONF
ClusterName=isolabtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
ReturnToService=2
StateSaveLocation=$cluster_dir/state
SlurmdSpoolDir=$cluster_dir/spool/slurmd-%n
SlurmctldPidFile=$cluster_dir/slurmctld.pid
SlurmdPidFile=$cluster_dir/slurmd.pid
SlurmctldLogFile=$cluster_dir/log/slurmctld.log
SlurmdLogFile=$cluster_dir/log/slurmd.log
NodeName=$host NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$cluster_dir/slurm.conf"
  slurmctld -D -f "$SLURM_CONF" > "$cluster_dir/log/slurmctld.out" 2>&1 &
  cluster_pids+=("$!")
  slurmd -D -f "$SLURM_CONF" > "$cluster_dir/log/slurmd.out" 2>&1 &
  cluster_pids+=("$!")
  local i
  for i in $(seq 1 60); do
    if sinfo -h -o '%t' 2>/dev/null | grep -q '^idle'; then
      return 0
    fi
    for p in "${cluster_pids[@]}"; do
      kill -0 "$p" 2>/dev/null || cluster_fail "daemon $p exited"
    done
    sleep 0.5
  done
  cluster_fail "the node did not become idle in 30 s"
}

cluster_stop() {
  local p
  for p in "${cluster_pids[@]}"; do
    kill "$p" 2>/dev/null || true
  done
  for p in "${cluster_pids[@]}"; do
    for _ in $(seq 1 50); do
      kill -0 "$p" 2>/dev/null || break
      sleep 0.1
    done
    kill -9 "$p" 2>/dev/null || true
  done
  cluster_pids=()
}
