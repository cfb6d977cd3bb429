#!/usr/bin/env bash
# disphctl against a real disphd on an ephemeral loopback port: submit --wait, status, list, logs,
# idempotent submit, cancel, fetch with resumed downloads (sha256 checked), preview, upload of initial
# conditions and a job from them, validate with an error,
# schema, exit statuses, a 429 retried into one job, authentication (exit 4), and the OpenAPI
# document's operations answered by the server.
# usage: disphctl_loopback.sh DISPHCTL DISPHD SOURCE_DIR WORK_DIR GROUP
# GROUP: jobs (validate ... OpenAPI) | limits (429 retried, authentication)
set -uo pipefail
ctl=$1 disphd=$2 source=$3 work=$4 group=$5
py=/usr/bin/python3
rm -rf "$work" && mkdir -p "$work"
failures=0
pids=()
cleanup() { for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done; wait 2>/dev/null; }
trap cleanup EXIT

pass() { echo "ok    $*"; }
fail() { echo "FAIL  $*"; failures=$((failures + 1)); }
# expect STATUS DESCRIPTION -- COMMAND...: runs the command, output in $work/out and $work/err
expect() {
  local want=$1 what=$2; shift 3
  "$@" >"$work/out" 2>"$work/err"
  local got=$?
  if [[ $got -eq $want ]]; then pass "$what (exit $got)"; else fail "$what: exit $got, expected $want"; cat "$work/err"; fi
}
contains() { if grep -q -- "$2" "$work/$1"; then pass "$3"; else fail "$3: '$2' not in $1:"; cat "$work/$1"; fi; }

start_server() {  # start_server NAME [disphd options...] -> sets $url
  local name=$1; shift
  "$disphd" --listen 127.0.0.1:0 --data "$work/$name" --threads-per-job 1 "$@" >"$work/$name.stdout" 2>"$work/$name.stderr" &
  pids+=($!)
  for _ in $(seq 100); do grep -q '^listening on ' "$work/$name.stdout" && break; sleep 0.1; done
  url="http://$(sed -n 's/^listening on //p' "$work/$name.stdout")"
  [[ $url != http:// ]] || { echo "disphd did not start:"; cat "$work/$name.stderr"; exit 1; }
}

# A tiny spec: 10 x 10 particles, a few snapshots (the time step is about 2.8 ms).
spec() {  # spec FILE STEPS INTERVAL
  $py - "$source/schemas/examples/uniform-pressure-2d.json" "$1" "$2" "$3" <<'PY'
import json, sys
spec = json.load(open(sys.argv[1]))
spec["name"] = "tiny"
spec["regions"][0]["spacing"] = 100
spec["stop"] = {"steps": int(sys.argv[3])}
spec["output"] = {"interval": float(sys.argv[4])} if float(sys.argv[4]) > 0 else {}
json.dump(spec, open(sys.argv[2], "w"))
PY
}
spec "$work/tiny.json" 30 0.02
spec "$work/long.json" 1000000 0

unset DISPH_TOKEN DISPH_TOKEN_FILE
ctl=("$ctl" --interval 0.2 --max-retry-wait 2)

if [[ $group == jobs ]]; then
start_server data
export DISPH_URL=$url

# --- validate, schema ------------------------------------------------------------------------------
expect 0 "validate a good spec" -- "${ctl[@]}" validate "$work/tiny.json"
contains out "100 fluid" "validate reports the particle count"
expect 1 "validate a spec with a bad value" -- "${ctl[@]}" validate "$work/tiny.json" --set /stop/steps=-5
contains err "422" "the 422 is printed"
contains err "/stop/steps" "the error names its JSON pointer"
[[ $(wc -l <"$work/err") -eq 1 ]] && pass "the error is one line" || fail "the error takes $(wc -l <"$work/err") lines"
printf '{"name": "x",\n  "dimension": 2,\n  oops }' >"$work/malformed.json"
expect 1 "validate a malformed spec" -- "${ctl[@]}" validate "$work/malformed.json"
contains err "line 3, column 3" "the malformed spec's error says where"
expect 0 "schema" -- "${ctl[@]}" schema
contains out '"\$schema"' "schema prints the JSON schema"

# --- submit --wait, status, list, logs ---------------------------------------------------------------
expect 0 "submit --wait of a tiny job" -- "${ctl[@]}" submit "$work/tiny.json" --name tiny --wait
contains out "successful" "the progress lines end with successful"
id=$(awk 'END {print $1}' "$work/out")
[[ $id =~ ^[0-9a-f]{16}$ ]] && pass "job id $id" || fail "no job id in the progress lines"
expect 0 "status" -- "${ctl[@]}" status "$id"
contains out "$id successful" "status shows the state"
expect 0 "status --json" -- "${ctl[@]}" --json status "$id"
$py -c 'import json,sys; j=json.load(open(sys.argv[1])); assert j["state"]=="successful" and j["progress"]["step"]>0' "$work/out" \
  && pass "status --json is the job resource" || fail "status --json"
expect 0 "list" -- "${ctl[@]}" list --limit 5
contains out "$id" "list shows the job"
expect 0 "list --json" -- "${ctl[@]}" --json list --limit 5
$py -c 'import json,sys; j=json.load(open(sys.argv[1])); assert set(j)=={"jobs","next_cursor"} and j["jobs"][0]["id"]==sys.argv[2]' "$work/out" "$id" \
  && pass "list --json has the API's shape {jobs, next_cursor}" || fail "list --json: $(head -c 200 "$work/out")"
expect 0 "list --state running" -- "${ctl[@]}" list --state running
grep -q "$id" "$work/out" && fail "list --state running shows a finished job" || pass "list --state filters"
expect 0 "logs" -- "${ctl[@]}" logs "$id"
[[ -s $work/out ]] && pass "the log is not empty" || fail "empty log"

# --- idempotent submit ---------------------------------------------------------------------------
expect 0 "submit with an idempotency key" -- "${ctl[@]}" submit "$work/tiny.json" --idempotency-key loopback-1
first=$(cat "$work/out")
expect 0 "the same submit again" -- "${ctl[@]}" submit "$work/tiny.json" --idempotency-key loopback-1
[[ $(cat "$work/out") == "$first" ]] && pass "same key, same job ($first)" || fail "second submit made $(cat "$work/out")"
contains err "already submitted" "the repeat is reported"
expect 1 "the same key with another body" -- "${ctl[@]}" submit "$work/tiny.json" --idempotency-key loopback-1 --set /stop/steps=31
contains err "409" "409 for a reused key"

# --- fetch, resumed ----------------------------------------------------------------------------
out=$work/fetched
expect 0 "fetch" -- "${ctl[@]}" fetch "$id" --dir "$out"
curl -fsS "$url/v1/jobs/$id/snapshots" >"$work/listing.json"
verify() {
  $py - "$work/listing.json" "$out" <<'PY'
import hashlib, json, os, sys
listing = json.load(open(sys.argv[1]))
names = [s["name"] for s in listing["snapshots"]]
assert len(names) >= 2, names
for s in listing["snapshots"]:
    data = open(os.path.join(sys.argv[2], s["name"]), "rb").read()
    assert len(data) == s["size"] and hashlib.sha256(data).hexdigest() == s["sha256"], s["name"]
    assert os.path.exists(os.path.join(sys.argv[2], s["xmf"].rsplit("/", 1)[1])), s["xmf"]
assert os.path.exists(os.path.join(sys.argv[2], "snapshots.xmf"))
assert sorted(f["name"] for f in listing["files"]) == ["diagnostics.csv", "run.json"], listing["files"]
assert json.load(open(os.path.join(sys.argv[2], "run.json")))["stop_reason"] == "steps"
assert open(os.path.join(sys.argv[2], "diagnostics.csv")).readline().startswith("time,step,")
assert not [f for f in os.listdir(sys.argv[2]) if f.endswith(".part") or f.endswith(".etag")]
print(len(names), "snapshots")
PY
}
verify >/dev/null && pass "every snapshot, .xmf, snapshots.xmf, run.json and diagnostics.csv fetched, sizes and sha256 match" || fail "fetched files differ"
first_snap=$($py -c 'import json,sys; print(json.load(open(sys.argv[1]))["snapshots"][0]["name"])' "$work/listing.json")
size=$(stat -c %s "$out/$first_snap")
truncate -s $((size / 2)) "$out/$first_snap"
expect 0 "fetch after truncating $first_snap" -- "${ctl[@]}" fetch "$id" --dir "$out"
contains out "$first_snap  $size bytes  resumed at $((size / 2)) bytes, sha256 ok" "the shortened file is resumed with Range"
contains out "up to date" "complete files are skipped"
verify >/dev/null && pass "after the resume every file matches its sha256" || fail "resumed file differs"
# An interrupted download: a .part with the ETag it came from continues; a stale ETag restarts it.
head -c 1000 "$out/$first_snap" >"$out/$first_snap.part"
printf '"%s"\n' "$($py -c 'import json,sys; print(json.load(open(sys.argv[1]))["snapshots"][0]["sha256"])' "$work/listing.json")" \
  >"$out/$first_snap.part.etag"
rm "$out/$first_snap"
expect 0 "fetch --file with a .part" -- "${ctl[@]}" fetch "$id" --dir "$out" --file "$first_snap"
contains out "resumed at 1000 bytes, sha256 ok" "the .part continues at its size (206)"
head -c 1000 "$out/$first_snap" >"$out/$first_snap.part"
echo '"0000stale"' >"$out/$first_snap.part.etag"
rm "$out/$first_snap"
expect 0 "fetch --file with a stale ETag" -- "${ctl[@]}" fetch "$id" --dir "$out" --file "$first_snap"
contains out "$first_snap  $size bytes  downloaded, sha256 ok" "If-Range mismatch -> whole file (200)"
verify >/dev/null && pass "files still match" || fail "files differ after the .part cases"
expect 1 "fetch --file of an unknown file" -- "${ctl[@]}" fetch "$id" --dir "$out" --file snapshot_9999.hdf5

# --- preview -------------------------------------------------------------------------------------
newest=$($py -c 'import json,sys; print(json.load(open(sys.argv[1]))["snapshots"][-1]["name"][:-5])' "$work/listing.json")
expect 0 "preview of the newest snapshot into the current directory" -- env -C "$work" "${ctl[@]}" preview "$id"
is_png() { $py -c 'import sys; d=open(sys.argv[1],"rb").read(); sys.exit(not (d[:8]==b"\x89PNG\r\n\x1a\n" and len(d)>10000))' "$1"; }
is_png "$work/$id-$newest.png" && pass "$id-$newest.png is a PNG of $(stat -c %s "$work/$id-$newest.png") bytes" \
  || fail "no PNG at $work/$id-$newest.png: $(cat "$work/out")"
expect 0 "preview of snapshot 0 with --out" -- "${ctl[@]}" preview "$id" 0 --out "$work/first.png"
curl -fsS -o "$work/first-curl.png" "$url/v1/jobs/$id/previews/0.png"
is_png "$work/first.png" && cmp -s "$work/first.png" "$work/first-curl.png" && pass "the saved preview is the server's PNG" \
  || fail "the saved preview differs from GET /v1/jobs/$id/previews/0.png"
expect 1 "preview of a snapshot the job does not have" -- "${ctl[@]}" preview "$id" 999
contains err "404" "404 printed"

# --- cancel, exit 3 -------------------------------------------------------------------------------
expect 0 "submit a long job" -- "${ctl[@]}" submit "$work/long.json"
long=$(cat "$work/out")
expect 0 "cancel it" -- "${ctl[@]}" cancel "$long"
expect 3 "status --watch of a dismissed job" -- "${ctl[@]}" status "$long" --watch
contains out "dismissed" "the watch ends with dismissed"
expect 1 "cancel again" -- "${ctl[@]}" cancel "$long"
contains err "409" "409 for cancelling an ended job"

# --- upload: initial conditions by reference ------------------------------------------------------
$py - "$work/ic.hdf5" "$work/ic.json" <<'PY'
import json, sys
import h5py, numpy as np
n, dx = 10, 0.1
g = (np.arange(n) + 0.5) * dx
x, y = np.meshgrid(g, g)
with h5py.File(sys.argv[1], "w") as f:   # SWIFT layout, an ideal gas (material id 0) with u only
    f.create_group("Header").attrs["Dimension"] = np.array([2], dtype="i4")
    p = f.create_group("PartType0")
    p["Coordinates"] = np.column_stack([x.ravel(), y.ravel(), np.zeros(n * n)])
    p["Velocities"] = np.zeros((n * n, 3))
    p["Masses"] = np.full(n * n, dx * dx)
    p["SmoothingLength"] = np.full(n * n, 2 * 1.3 * dx / 1.897367)   # SWIFT's h (support 1.897 h in 2-D)
    p["InternalEnergy"] = np.full(n * n, 718 * 300.0)
    p["ParticleIDs"] = np.arange(n * n, dtype="u8")
    p["MaterialIDs"] = np.zeros(n * n, dtype="i4")
json.dump({"name": "uploaded", "dimension": 2, "domain": {"min": [0, 0], "max": [1, 1]},
           "materials": [{"name": "air", "eos": {"type": "ideal-gas", "c_V": 718}}],
           "initial_conditions": "REFERENCE", "boundaries": {"x": "periodic", "y": "periodic"},
           "stop": {"steps": 5}}, open(sys.argv[2], "w"))
PY
expect 0 "upload an initial-conditions file" -- "${ctl[@]}" upload "$work/ic.hdf5"
ref=$(cat "$work/out")
[[ $ref == "upload:sha256:$(sha256sum "$work/ic.hdf5" | cut -d' ' -f1)" ]] && pass "it prints upload:sha256:<its sha256>" \
  || fail "upload printed '$ref'"
expect 0 "upload it again" -- "${ctl[@]}" upload "$work/ic.hdf5"
[[ $(cat "$work/out") == "$ref" ]] && pass "the same reference again" || fail "a second upload printed $(cat "$work/out")"
sed "s/REFERENCE/$ref/" "$work/ic.json" >"$work/ic-ref.json"
expect 0 "submit --wait a spec naming the upload" -- "${ctl[@]}" submit "$work/ic-ref.json" --wait
printf 'not hdf5\n' >"$work/not.hdf5"
expect 1 "upload a file that is not HDF5" -- "${ctl[@]}" upload "$work/not.hdf5"
contains err "400" "400 printed"
expect 1 "upload a missing file" -- "${ctl[@]}" upload "$work/missing.hdf5"

# --- usage and errors ----------------------------------------------------------------------------
expect 2 "no command" -- "${ctl[@]}"
expect 2 "a malformed job id" -- "${ctl[@]}" status not-an-id
expect 1 "an unknown job" -- "${ctl[@]}" status 0123456789abcdef
contains err "404" "404 printed"
expect 2 "a bad DISPH_URL" -- env DISPH_URL=ftp://x "${ctl[@]}" list
expect 1 "an unreadable spec" -- "${ctl[@]}" submit "$work/missing.json"
expect 0 "health" -- "${ctl[@]}" health

# --- OpenAPI: every documented operation answered with a documented status -------------------------
expect 0 "the server answers every operation of schemas/openapi.json" -- \
  $py "$source/tests/client/check_openapi.py" "$source" --server "$url" --job "$id"
[[ $failures -eq 0 ]] || cat "$work/out"
fi

if [[ $group == limits ]]; then

# --- 429 retried: the queue holds one job; a submit waits for room and makes exactly one job -------
cat >"$work/small-queue.json" <<'JSON'
{"workers": 1, "limits": {"max_queued": 1}}
JSON
start_server queue --config "$work/small-queue.json"
busy=$(DISPH_URL=$url "${ctl[@]}" submit "$work/long.json")
waiting=$(DISPH_URL=$url "${ctl[@]}" submit "$work/long.json")
(sleep 1.5; DISPH_URL=$url "${ctl[@]}" cancel "$waiting" >/dev/null) &
expect 0 "submit while the queue is full" -- env DISPH_URL="$url" "${ctl[@]}" submit "$work/tiny.json" --idempotency-key queued-1
retried=$(cat "$work/out")
contains err "server busy (429), retrying in 2000 ms" "the 429 is retried, the wait capped by --max-retry-wait"
n=$(curl -fsS "$url/v1/jobs?limit=50" | $py -c 'import json,sys; print(len(json.load(sys.stdin)["jobs"]))')
[[ $n -eq 3 ]] && pass "one new job ($retried) after the retries, 3 in all" || fail "$n jobs after the retried submit"
DISPH_URL=$url "${ctl[@]}" cancel "$busy" >/dev/null

# --- authentication -------------------------------------------------------------------------------
mkdir -p "$work/auth"
reader=$("$disphd" token add --scopes read --data "$work/auth" 2>/dev/null)
start_server auth
expect 4 "no token on a server with tokens" -- env DISPH_URL="$url" "${ctl[@]}" list
contains err "401" "401 printed"
expect 4 "a wrong token" -- env DISPH_URL="$url" DISPH_TOKEN=wrong "${ctl[@]}" list
expect 0 "a read token lists" -- env DISPH_URL="$url" DISPH_TOKEN="$reader" "${ctl[@]}" list
expect 4 "a read token cannot submit" -- env DISPH_URL="$url" DISPH_TOKEN="$reader" "${ctl[@]}" submit "$work/tiny.json"
contains err "403" "403 printed"
printf '%s\n' "$reader" >"$work/token" && chmod 600 "$work/token"
expect 0 "the token from --token-file" -- env DISPH_URL="$url" "${ctl[@]}" --token-file "$work/token" list
expect 2 "no --token option exists" -- env DISPH_URL="$url" "${ctl[@]}" --token "$reader" list
fi

echo "$failures failures"
[[ $failures -eq 0 ]]
