#!/usr/bin/env bash
# The team's MLflow tracking server: `mlflow server` on a PostgreSQL database, with an
# artifact root, everything kept in one folder (docs/tracking.md, "Team setup").
#
#   scripts/team_server.sh start DIR [--port 5000] [--pg-port 5433] [--host 127.0.0.1]
#   scripts/team_server.sh stop DIR
#   scripts/team_server.sh status DIR
#
# start: creates DIR/postgres (a PostgreSQL cluster made with Debian's initdb) and its
# database `mlflow` if they are missing, starts PostgreSQL on 127.0.0.1:PG_PORT (never on
# another address: only the MLflow server talks to it), then `mlflow server` on HOST:PORT
# with artifacts under DIR/artifacts, waits until it answers /health and prints the tracking
# URI (the only line on stdout), e.g.  http://127.0.0.1:5000
# Jobs log to it with  python -m validate ... tracking.uri=http://127.0.0.1:5000
# stop: stops the MLflow server, then PostgreSQL. status: prints the URI if it is running.
#
# Environment: PYTHON (the interpreter that has mlflow and psycopg2; default python3),
# PG_BIN (folder with initdb and pg_ctl; default the newest /usr/lib/postgresql/*/bin),
# PG_USER (the account PostgreSQL runs as when this script runs as root; default postgres:
# PostgreSQL refuses to run as root), MLFLOW_WORKERS (server workers; default 2),
# START_TIMEOUT_S (default 120).
#
# The database role `mlflow` has a random password kept in DIR/pgpass (mode 600, libpq's
# password file); the server reads it through PGPASSFILE, so it is in no command line.
# Exit status: 0 done, 1 failed (the log's tail is printed), 2 bad usage or missing tools.
set -euo pipefail

usage() {
    sed -n '5,7p' "$0" | sed 's/^# \{0,3\}//' >&2
    exit 2
}
fail() { echo "team_server: $*" >&2; exit 1; }
refuse() { echo "team_server: $*" >&2; exit 2; }
note() { echo "team_server: $*" >&2; }

[ $# -ge 2 ] || usage
command=$1
dir=$2
shift 2
port=5000
pg_port=5433
host=127.0.0.1
while [ $# -gt 0 ]; do
    case $1 in
        --port) port=${2:?--port needs a value}; shift 2 ;;
        --pg-port) pg_port=${2:?--pg-port needs a value}; shift 2 ;;
        --host) host=${2:?--host needs a value}; shift 2 ;;
        *) refuse "unknown option $1 (allowed: --port N, --pg-port N, --host ADDR)" ;;
    esac
done
for value in "$port" "$pg_port"; do
    if ! [[ $value =~ ^[0-9]+$ ]] || [ "$value" -lt 1 ] || [ "$value" -gt 65535 ]; then
        refuse "port $value is not an integer in [1, 65535]"
    fi
done
case $command in start | stop | status) ;; *) usage ;; esac

dir=$(realpath -m -- "$dir")
if [ ! -d "$dir" ]; then
    case $command in
        stop) note "nothing to stop: no folder $dir"; exit 0 ;;
        status) note "not running (no folder $dir)"; exit 1 ;;
    esac
fi
pgdata=$dir/postgres
socket_dir=$dir/run
artifacts=$dir/artifacts
logs=$dir/logs
state=$dir/server.env      # PORT, PG_PORT, HOST of the running server
pid_file=$dir/mlflow.pid
pgpass=$dir/pgpass
python=${PYTHON:-python3}
workers=${MLFLOW_WORKERS:-2}
timeout_s=${START_TIMEOUT_S:-120}

# ------------------------------------------------------------------ PostgreSQL binaries, user
find_pg_bin() {
    if [ -n "${PG_BIN:-}" ]; then
        echo "$PG_BIN"
        return
    fi
    local found
    found=$(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -n 1 || true)
    echo "$found"
}
pg_bin=$(find_pg_bin)
if [ -z "$pg_bin" ] || [ ! -x "$pg_bin/initdb" ] || [ ! -x "$pg_bin/pg_ctl" ]; then
    refuse "PostgreSQL's initdb/pg_ctl not found (PG_BIN=${PG_BIN:-unset}, /usr/lib/postgresql/*/bin);" \
        "install them: apt-get install postgresql"
fi

if [ "$(id -u)" = 0 ]; then
    pg_user=${PG_USER:-postgres}
    id "$pg_user" >/dev/null 2>&1 ||
        refuse "PostgreSQL refuses to run as root and user $pg_user does not exist (set PG_USER)"
    as_pg() { runuser -u "$pg_user" -- "$@"; }
else
    pg_user=$(id -un)
    as_pg() { "$@"; }
fi

# ------------------------------------------------------------------------------- state
mlflow_pid() {
    [ -f "$pid_file" ] || return 1
    local pid
    pid=$(cat "$pid_file")
    # alive, and still the MLflow server (not another process that got the number later)
    kill -0 "$pid" 2>/dev/null || return 1
    local cmdline
    cmdline=$(tr '\0' ' ' <"/proc/$pid/cmdline" 2>/dev/null) || return 1
    [[ $cmdline == *"-m mlflow server"* ]] && echo "$pid"
}
pg_running() { [ -f "$pgdata/postmaster.pid" ] && as_pg "$pg_bin/pg_ctl" -D "$pgdata" status >/dev/null 2>&1; }
saved() { sed -n "s/^$1=//p" "$state" 2>/dev/null; }
uri_of() { echo "http://$1:$2"; }

case $command in
status)
    if pid=$(mlflow_pid); then
        note "MLflow server running (pid $pid); PostgreSQL $(pg_running && echo running || echo STOPPED)"
        uri_of "$(saved HOST)" "$(saved PORT)"
        exit 0
    fi
    note "not running ($dir)"
    exit 1
    ;;
stop)
    if pid=$(mlflow_pid); then
        # The server runs in its own session: stop its whole process group (gunicorn/uvicorn
        # workers included), politely first.
        kill -TERM -- "-$pid" 2>/dev/null || kill -TERM "$pid" 2>/dev/null || true
        for _ in $(seq 1 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
        kill -KILL -- "-$pid" 2>/dev/null || true
        note "MLflow server stopped (pid $pid)"
    fi
    rm -f "$pid_file"
    if pg_running; then
        as_pg "$pg_bin/pg_ctl" -D "$pgdata" stop -m fast -w >/dev/null
        note "PostgreSQL stopped"
    fi
    exit 0
    ;;
esac

# ------------------------------------------------------------------------------- start
if pid=$(mlflow_pid); then
    note "already running (pid $pid); stop it first to change ports"
    uri_of "$(saved HOST)" "$(saved PORT)"
    exit 0
fi
"$python" -c "import mlflow, psycopg2" 2>/dev/null ||
    refuse "$python cannot import mlflow and psycopg2 (pip install '.[cluster]'; or set PYTHON)"
# PostgreSQL reads its data folder as $pg_user: every folder above it must be searchable.
existing=$dir
while [ ! -e "$existing" ]; do existing=$(dirname "$existing"); done
if ! as_pg test -x "$existing"; then
    refuse "user $pg_user cannot reach $dir (a folder above it is not searchable by $pg_user);" \
        "choose a folder it can reach, e.g. under /srv or /var/tmp"
fi
mkdir -p "$artifacts" "$logs"

if [ ! -f "$pgdata/PG_VERSION" ]; then
    note "creating the PostgreSQL cluster in $pgdata (user $pg_user)"
    mkdir -p "$pgdata" "$socket_dir"
    chmod 700 "$pgdata"
    [ "$(id -u)" = 0 ] && chown "$pg_user" "$pgdata" "$socket_dir"
    # Local socket: the cluster's owner only (peer); TCP: passwords (scram-sha-256).
    as_pg "$pg_bin/initdb" -D "$pgdata" --auth-local=peer --auth-host=scram-sha-256 \
        --encoding=UTF8 --locale=C >"$logs/initdb.log" 2>&1 ||
        { tail -n 20 "$logs/initdb.log" >&2; fail "initdb failed (log: $logs/initdb.log)"; }
    {
        echo "# written by scripts/team_server.sh: TCP on the loopback only, socket in $socket_dir"
        echo "listen_addresses = '127.0.0.1'"
        echo "unix_socket_directories = '$socket_dir'"
    } | as_pg tee -a "$pgdata/postgresql.conf" >/dev/null
fi
mkdir -p "$socket_dir"
touch "$logs/postgres.log"
[ "$(id -u)" = 0 ] && chown "$pg_user" "$socket_dir" "$logs/postgres.log"

if ! pg_running; then
    as_pg "$pg_bin/pg_ctl" -D "$pgdata" -l "$logs/postgres.log" -o "-p $pg_port" -w -t 60 start \
        >/dev/null || { tail -n 20 "$logs/postgres.log" >&2; fail "PostgreSQL did not start"; }
fi
pg_port_now=$(as_pg "$pg_bin/psql" -h "$socket_dir" -p "$pg_port" -d postgres -tAc "SHOW port" 2>/dev/null || true)
[ "$pg_port_now" = "$pg_port" ] ||
    fail "PostgreSQL of $pgdata is running on another port ($pg_port_now); stop it first"

# The database and its role (once; the password is random and stays in $pgpass).
if [ ! -s "$pgpass" ]; then
    password=$("$python" -c "import secrets; print(secrets.token_hex(24))")
    (umask 077 && echo "127.0.0.1:*:mlflow:mlflow:$password" >"$pgpass")
    printf "SET client_min_messages = warning;\nDROP ROLE IF EXISTS mlflow;\nCREATE ROLE mlflow LOGIN PASSWORD '%s';\n" "$password" |
        as_pg "$pg_bin/psql" -q -v ON_ERROR_STOP=1 -h "$socket_dir" -p "$pg_port" -d postgres >/dev/null ||
        { rm -f "$pgpass"; fail "could not create the database role mlflow"; }
fi
if [ "$(as_pg "$pg_bin/psql" -h "$socket_dir" -p "$pg_port" -d postgres -tAc \
    "SELECT 1 FROM pg_database WHERE datname = 'mlflow'")" != 1 ]; then
    as_pg "$pg_bin/psql" -q -v ON_ERROR_STOP=1 -h "$socket_dir" -p "$pg_port" -d postgres \
        -c "CREATE DATABASE mlflow OWNER mlflow" >/dev/null || fail "could not create database mlflow"
    note "created database mlflow"
fi

# ------------------------------------------------------------------------ the MLflow server
# psycopg2 named explicitly: SQLAlchemy 2.1 maps a bare postgresql:// to psycopg (3).
backend="postgresql+psycopg2://mlflow@127.0.0.1:$pg_port/mlflow"
note "starting mlflow server on $host:$port (backend $backend, artifacts $artifacts)"
# The server's background job runner (MLflow's GenAI jobs) is not used by the app and
# slows the start-up; export MLFLOW_SERVER_ENABLE_JOB_EXECUTION=true to keep it.
# In a session of its own (so `stop` ends its workers with it), detached from this shell.
PGPASSFILE=$pgpass MLFLOW_SERVER_ENABLE_JOB_EXECUTION=${MLFLOW_SERVER_ENABLE_JOB_EXECUTION:-false} \
    "$python" - "$logs/mlflow.log" "$pid_file" "$python" -m mlflow server \
    --backend-store-uri "$backend" \
    --artifacts-destination "$artifacts" \
    --host "$host" --port "$port" --workers "$workers" <<'PY'
import subprocess, sys
log, pid_file, *command = sys.argv[1:]
with open(log, "w") as out:
    proc = subprocess.Popen(command, stdin=subprocess.DEVNULL, stdout=out, stderr=subprocess.STDOUT,
                            start_new_session=True)
with open(pid_file, "w") as handle:
    handle.write(f"{proc.pid}\n")
PY
pid=$(cat "$pid_file")
printf 'HOST=%s\nPORT=%s\nPG_PORT=%s\n' "$host" "$port" "$pg_port" >"$state"

uri=$(uri_of "$host" "$port")
deadline=$((SECONDS + timeout_s))
until "$python" -c "import sys, urllib.request; urllib.request.urlopen(sys.argv[1] + '/health', timeout=2)" \
    "$uri" 2>/dev/null; do
    if ! kill -0 "$pid" 2>/dev/null; then
        rm -f "$pid_file"
        tail -n 30 "$logs/mlflow.log" >&2
        fail "mlflow server exited (log: $logs/mlflow.log); PostgreSQL is still running ($0 stop $dir)"
    fi
    if [ "$SECONDS" -ge "$deadline" ]; then
        tail -n 30 "$logs/mlflow.log" >&2
        fail "mlflow server not ready after $timeout_s s (log: $logs/mlflow.log; $0 stop $dir)"
    fi
    sleep 0.5
done
note "ready: $uri (stop with: $0 stop $dir)"
echo "$uri"
