#!/usr/bin/env bash
# Forecasts over HTTP against real servers on 127.0.0.1: lighttpd (Debian)
# serving a fixture for a normal fetch, a cached second run that transfers
# nothing (304), an interrupted transfer resumed (206), a 404; and a small
# Python server for a body cut short and a server that never answers. Every
# server is stopped by its pid.
# Usage: remote_fetch_test.sh GLIDEPATH GLIDEPATH_FIXTURE
set -u
glidepath=$1 fixture=$2
work=$(mktemp -d)
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null; wait "$p" 2>/dev/null; done; rm -rf "$work"; }
trap cleanup EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
command -v lighttpd >/dev/null || command -v /usr/sbin/lighttpd >/dev/null || { echo "FAIL: lighttpd is not installed (scripts/setup.sh)"; exit 1; }
lighttpd=$(command -v lighttpd || echo /usr/sbin/lighttpd)
export GLIDEPATH_CACHE_DIR=$work/cache

free_port() { /usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()'; }
wait_port() {  # PORT: until something listens there (at most 10 s)
  for _ in $(seq 100); do
    /usr/bin/python3 -c "import socket,sys; s=socket.socket(); sys.exit(s.connect_ex(('127.0.0.1', $1)))" && return 0
    sleep 0.1
  done
  return 1
}
# lighttpd on PORT serving $work/www, optionally throttled to KB/s.
start_lighttpd() {
  local port=$1 throttle=${2:-0}
  cat >"$work/lighttpd.conf" <<CONF
server.document-root = "$work/www"
server.bind = "127.0.0.1"
server.port = $port
server.errorlog = "$work/lighttpd.error.log"
server.modules = ("mod_accesslog")
accesslog.filename = "$work/access.log"
mimetype.assign = (".nc" => "application/x-netcdf")
CONF
  [ "$throttle" -gt 0 ] && echo "connection.kbytes-per-second = $throttle" >>"$work/lighttpd.conf"
  "$lighttpd" -D -f "$work/lighttpd.conf" &
  lighttpd_pid=$!
  pids+=("$lighttpd_pid")
  wait_port "$port" || fail "lighttpd did not start: $(cat "$work/lighttpd.error.log" 2>/dev/null)"
}
stop_lighttpd() { kill "$lighttpd_pid"; wait "$lighttpd_pid" 2>/dev/null; }
logged() {  # STATUS: the access log holds an answer with that status (lighttpd writes it shortly after; under load, seconds)
  for _ in $(seq 150); do grep -q "\" $1 " "$work/access.log" 2>/dev/null && return 0; sleep 0.1; done
  return 1
}

mkdir -p "$work/www"
# About 250 KB: a transfer throttled to 50 KB/s is interrupted after 2 s.
"$fixture" --flow tidal_jet --hours 72 --step-hours 1 --out "$work/www/forecast.nc" >/dev/null || fail "fixture"
"$glidepath" tiles "$work/www/forecast.nc" --spacing 5000 --depth 0,100 --quiet --out "$work/local.tile"
port=$(free_port)
url=http://127.0.0.1:$port/forecast.nc

# 1. A normal fetch: the same tile as from the local file.
start_lighttpd "$port"
"$glidepath" tiles "$url" --spacing 5000 --depth 0,100 --quiet --out "$work/remote.tile" 2>"$work/err1" || fail "fetch: $(cat "$work/err1")"
grep -q "fetched" "$work/err1" || fail "fetch: not reported: $(cat "$work/err1")"
[ "$("$glidepath" info "$work/remote.tile" | grep -E '^(times|currents)')" = "$("$glidepath" info "$work/local.tile" | grep -E '^(times|currents)')" ] ||
  fail "the fetched forecast gave another tile"
# 2. Again: the server says unchanged (304), nothing is transferred.
"$glidepath" tiles "$url" --spacing 5000 --depth 0,100 --quiet --out "$work/remote2.tile" 2>"$work/err2" || fail "cached: $(cat "$work/err2")"
grep -q "unchanged on the server, the cached copy used" "$work/err2" || fail "cached: $(cat "$work/err2")"
logged 304 || fail "cached: the server did not answer 304: $(cat "$work/access.log")"
# 3. A 404.
out=$("$glidepath" tiles "http://127.0.0.1:$port/missing.nc" --out "$work/missing.tile" 2>&1); code=$?
[ "$code" -eq 2 ] && grep -q "HTTP 404 (not found)" <<<"$out" || fail "404: exit $code: $out"
[ -e "$work/missing.tile" ] && fail "404: an output was written"
stop_lighttpd

# 4. An interrupted transfer (killed half way through a throttled one), resumed.
rm -rf "$GLIDEPATH_CACHE_DIR"
start_lighttpd "$port" 50
"$glidepath" tiles "$url" --spacing 5000 --depth 0,100 --quiet --out "$work/interrupted.tile" 2>/dev/null &
client=$!
sleep 2
kill -TERM "$client" 2>/dev/null; wait "$client" 2>/dev/null  # (a background job ignores SIGINT)
stop_lighttpd
part=$(ls "$GLIDEPATH_CACHE_DIR"/*.part 2>/dev/null | head -1)
[ -n "$part" ] && [ -s "$part" ] || fail "interrupted: no partial download kept"
start_lighttpd "$port"
"$glidepath" tiles "$url" --spacing 5000 --depth 0,100 --quiet --out "$work/resumed.tile" 2>"$work/err4" || fail "resume: $(cat "$work/err4")"
grep -q "resumed and fetched" "$work/err4" || fail "resume: not resumed: $(cat "$work/err4")"
logged 206 || fail "resume: the server did not answer 206: $(cat "$work/access.log")"
[ "$("$glidepath" info "$work/resumed.tile" | grep -E '^(times|currents)')" = "$("$glidepath" info "$work/local.tile" | grep -E '^(times|currents)')" ] ||
  fail "the resumed forecast gave another tile"
stop_lighttpd

# 5. A body cut short, and a server that never answers.
cat >"$work/bad_server.py" <<'PY'
import socket, sys, threading
port, mode = int(sys.argv[1]), sys.argv[2]
s = socket.socket(); s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1); s.bind(("127.0.0.1", port)); s.listen(8)
while True:
    c, _ = s.accept()
    c.recv(65536)
    if mode == "short":
        c.sendall(b"HTTP/1.1 200 OK\r\nContent-Length: 1000\r\nETag: \"x1\"\r\nConnection: close\r\n\r\n" + b"x" * 500)
        c.close()
    else:
        threading.Timer(60, c.close).start()  # holds the connection, says nothing
PY
short_port=$(free_port)
/usr/bin/python3 "$work/bad_server.py" "$short_port" short &
pids+=($!)
wait_port "$short_port"
out=$("$glidepath" tiles "http://127.0.0.1:$short_port/cut.nc" --out "$work/cut.tile" 2>&1); code=$?
[ "$code" -eq 2 ] && grep -q "cut short after 500 of 1000 bytes; run again to resume" <<<"$out" || fail "cut short: exit $code: $out"
silent_port=$(free_port)
/usr/bin/python3 "$work/bad_server.py" "$silent_port" silent &
pids+=($!)
wait_port "$silent_port"
out=$(GLIDEPATH_HTTP_STALL_S=2 "$glidepath" tiles "http://127.0.0.1:$silent_port/slow.nc" --out "$work/slow.tile" 2>&1); code=$?
[ "$code" -eq 2 ] && grep -q "timed out" <<<"$out" || fail "time-out: exit $code: $out"

[ "$failures" -eq 0 ] && echo "remote fetch tests passed"
exit "$failures"
