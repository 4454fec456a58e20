#!/usr/bin/env bash
# Throwaway single-node SLURM cluster on this host (Debian 12, root, no systemd).
# Usage: [WITH_SLURMDBD=1] bash slurm-up.sh [STATE_DIR]      stop: bash slurm-down.sh [STATE_DIR]
# Writes /etc/slurm/slurm.conf (the slurm-jobstep plugin ignores SLURM_CONF inside jobs), so it
# refuses to run where a slurm.conf exists that this script did not write (a real cluster).
# Recipe and pitfalls: docs of the project (README "Running on a SLURM cluster").
set -euo pipefail
MARK="# written by polysusp .ci/slurm-up.sh"
if [ -e /etc/slurm/slurm.conf ] && ! grep -qF "$MARK" /etc/slurm/slurm.conf; then
  echo "slurm-up.sh: /etc/slurm/slurm.conf exists and was not written by this script; not touching a real cluster" >&2
  exit 1
fi
if sinfo -h -o %T 2>/dev/null | grep -qx idle && grep -qF "$MARK" /etc/slurm/slurm.conf 2>/dev/null; then
  echo "SLURM already up (local test cluster)"; exit 0
fi
SLURM_DIR=${1:-/tmp/slurm-local}
WITH_SLURMDBD=${WITH_SLURMDBD:-0}
export DEBIAN_FRONTEND=noninteractive
PKGS="slurmctld slurmd slurm-client munge"
[ "$WITH_SLURMDBD" = 1 ] && PKGS="$PKGS slurmdbd mariadb-server"
missing=$(for p in $PKGS; do dpkg-query -W -f='${Status}\n' "$p" 2>/dev/null | grep -q "install ok installed" || echo "$p"; done)
[ -z "$missing" ] || apt-get install -y -q --no-install-recommends $missing >/dev/null

# munge: postinst created /etc/munge/munge.key; without systemd only /run/munge is missing
[ -s /etc/munge/munge.key ] || { mungekey --create --force; chown munge:munge /etc/munge/munge.key; chmod 400 /etc/munge/munge.key; }
install -d -o munge -g munge -m 0755 /run/munge
if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
  runuser -u munge -- /usr/sbin/munged            # forks; PID in /run/munge/munged.pid
  for _ in $(seq 50); do munge -n 2>/dev/null | unmunge >/dev/null 2>&1 && break; sleep 0.1; done
fi

mkdir -p "$SLURM_DIR"/{state,spool,log} /etc/slurm
NODE=$(hostname -s); CPUS=$(nproc)
MEM_MB=$(( $(awk '/MemTotal/{print $2}' /proc/meminfo) / 1024 - 2048 ))
[ "$MEM_MB" -ge 1024 ] || MEM_MB=1024

if [ "$WITH_SLURMDBD" = 1 ]; then
  ACCT="AccountingStorageType=accounting_storage/slurmdbd
AccountingStorageHost=localhost"
  install -d -o mysql -g mysql -m 0755 /run/mysqld
  if ! mariadb -e 'select 1' >/dev/null 2>&1; then
    nohup /usr/sbin/mariadbd --user=mysql --skip-networking --pid-file=/run/mysqld/mysqld.pid \
      --socket=/run/mysqld/mysqld.sock > "$SLURM_DIR/log/mariadb.log" 2>&1 &
    for _ in $(seq 100); do mariadb -e 'select 1' >/dev/null 2>&1 && break; sleep 0.2; done
  fi
  mariadb -e "CREATE USER IF NOT EXISTS 'slurm'@'localhost' IDENTIFIED BY 'slurmpw';
              GRANT ALL ON slurm_acct_db.* TO 'slurm'@'localhost'; FLUSH PRIVILEGES;"
  cat > /etc/slurm/slurmdbd.conf <<CONF
AuthType=auth/munge
DbdHost=localhost
DbdAddr=127.0.0.1
SlurmUser=root
PidFile=$SLURM_DIR/slurmdbd.pid
LogFile=$SLURM_DIR/log/slurmdbd.log
StorageType=accounting_storage/mysql
StorageHost=localhost
StorageLoc=slurm_acct_db
StorageUser=slurm
StoragePass=slurmpw
CONF
  chmod 600 /etc/slurm/slurmdbd.conf              # slurmdbd refuses a world-readable file
else
  ACCT="AccountingStorageType=accounting_storage/none"
fi

# MUST be /etc/slurm/slurm.conf: the slurm-jobstep plugin drops SLURM_CONF inside jobs
cat > /etc/slurm/slurm.conf <<CONF
$MARK
ClusterName=localci
SlurmctldHost=$NODE(127.0.0.1)
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
MpiDefault=none
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
ReturnToService=2
SlurmctldPidFile=$SLURM_DIR/slurmctld.pid
SlurmdPidFile=$SLURM_DIR/slurmd.pid
StateSaveLocation=$SLURM_DIR/state
SlurmdSpoolDir=$SLURM_DIR/spool
SlurmctldLogFile=$SLURM_DIR/log/slurmctld.log
SlurmdLogFile=$SLURM_DIR/log/slurmd.log
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
MinJobAge=3600
$ACCT
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
NodeName=$NODE NodeAddr=127.0.0.1 CPUs=$CPUS RealMemory=$MEM_MB State=UNKNOWN
PartitionName=debug Nodes=$NODE Default=YES MaxTime=INFINITE State=UP
CONF

if [ "$WITH_SLURMDBD" = 1 ]; then
  slurmdbd
  for _ in $(seq 100); do sacctmgr -n list cluster >/dev/null 2>&1 && break; sleep 0.2; done
  sacctmgr -n list cluster format=cluster | grep -qw localci || sacctmgr -i add cluster localci >/dev/null
fi
slurmctld
slurmd
for _ in $(seq 100); do sinfo -h -o %T 2>/dev/null | grep -qx idle && break; sleep 0.2; done
if ! sinfo -h -o %T | grep -qx idle; then
  echo "slurm node did not become idle" >&2; tail -n 20 "$SLURM_DIR"/log/*.log >&2; exit 1
fi
echo "SLURM up: node=$NODE cpus=$CPUS mem=${MEM_MB}M partition=debug slurmdbd=$WITH_SLURMDBD state=$SLURM_DIR"
