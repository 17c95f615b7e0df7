#!/usr/bin/env bash
# The scripted fault run (issue 13): the README's promise "a failed run leaves no partial
# output; an interrupted study resumes byte-exact", tested on the built binary with real
# faults rather than in-process ones.
#
#  (a) A study big enough to take a few seconds is killed with SIGKILL in the middle of its
#      writes (three times, each after records.jsonl has grown), resumed to the end, and
#      compared with an uninterrupted run of the same study: every file byte for byte
#      (manifest.json without its `invocation`: command line and wall time), and no staging,
#      moved-aside or temporary file left.
#  (b) `reproduce` writes into a tmpfs with 1 MiB free (a filler takes the rest), which fills
#      up: it must fail with a one-line error, exit non-zero, and leave nothing in the tmpfs.
#      The filler is then deleted and the same command re-run into the same directory: the
#      result must equal a reproduce on a normal disk byte for byte (manifest.json without
#      `invocation` and `timings`). Then a second result is attempted over the first on a
#      full disk: refused by the disk, the first must be intact and nothing else left.
#
#   bash scripts/fault-run.sh [path/to/entrobot]
#
# The binary defaults to the release build, else the debug build, under $CARGO_TARGET_DIR
# (default target/). Part (b) mounts a tmpfs: as root, or inside `unshare -rm` (a user and
# mount namespace) when that is allowed; otherwise it says SKIPPED and the script fails,
# unless ENTROBOT_FAULT_SKIP_OK=1.
set -euo pipefail
script=$(realpath "$0")
cd "$(dirname "$script")/.."
target="${CARGO_TARGET_DIR:-target}"
if [[ $# -ge 1 ]]; then
  bin="$1"
elif [[ -x "$target/release/entrobot" ]]; then
  bin="$target/release/entrobot"
else
  bin="$target/debug/entrobot"
fi
test -x "$bin" || { echo "error: $bin is not an executable; build it with cargo build -p entrobot-cli"; exit 1; }
bin=$(realpath "$bin")

# Not root: try again in a user and mount namespace, where mounting a tmpfs is allowed.
if [[ $(id -u) != 0 && -z "${ENTROBOT_FAULT_IN_NS:-}" ]] && unshare -rm true 2>/dev/null; then
  echo "-- not root: running in a user and mount namespace (unshare -rm)"
  ENTROBOT_FAULT_IN_NS=1 exec unshare -rm -- bash "$script" "$bin"
fi

# Slurm's array variables would make every run a shard.
unset SLURM_ARRAY_TASK_ID SLURM_ARRAY_TASK_MIN SLURM_ARRAY_TASK_COUNT

tmp=$(mktemp -d /tmp/entrobot-fault.XXXXXX)
mnt="$tmp/mnt"
mounted=""
child=""
cleanup() {
  local rc=$?
  if [[ -n "$child" ]] && kill -0 "$child" 2>/dev/null; then kill -9 "$child" 2>/dev/null || true; fi
  if [[ -n "$mounted" ]]; then umount "$mnt" 2>/dev/null || true; fi
  rm -rf "$tmp"
  exit $rc
}
trap cleanup EXIT

fail() { echo "FAIL: $*"; exit 1; }

# same DIR_A DIR_B: the same files (hidden ones too; `.lock` only present, it holds a PID),
# byte for byte, manifest.json as JSON without its invocation and timings.
same() {
  python3 - "$1" "$2" <<'EOF'
import json, os, sys
a, b = sys.argv[1], sys.argv[2]
def files(root):
    out = {}
    for d, _, names in os.walk(root):
        for n in names:
            p = os.path.join(d, n)
            out[os.path.relpath(p, root)] = p
    return out
fa, fb = files(a), files(b)
if sorted(fa) != sorted(fb):
    print(f"different files: only in {a}: {sorted(set(fa) - set(fb))}; only in {b}: {sorted(set(fb) - set(fa))}")
    sys.exit(1)
bad = []
for rel in sorted(fa):
    if os.path.basename(rel) == ".lock":
        continue
    x, y = open(fa[rel], "rb").read(), open(fb[rel], "rb").read()
    if os.path.basename(rel) == "manifest.json":
        x, y = json.loads(x), json.loads(y)
        for m in (x, y):
            m.pop("invocation", None)
            m.pop("timings", None)
    if x != y:
        bad.append(rel)
if bad:
    print(f"{len(bad)} of {len(fa)} files differ between {a} and {b}: {bad}")
    sys.exit(1)
print(f"   {len(fa)} files identical")
EOF
}

# no_strays DIR: nothing of a transaction left in DIR or beside it.
no_strays() {
  local dir="$1" left
  left=$(find "$(dirname "$dir")" -maxdepth 1 -name ".$(basename "$dir").entrobot-*"; find "$dir" -name '.entrobot-*' -o -name '*.tmp' 2>/dev/null)
  [[ -z "$left" ]] || fail "stray files left: $left"
}

lines() { if [[ -f "$1/records.jsonl" ]]; then wc -l <"$1/records.jsonl"; else echo 0; fi; }

echo "== fault run with $bin"

# ---- (a) a study killed with SIGKILL mid-write, resumed, equal to an uninterrupted run
study=(study --trials 3000 --runs 5 --seed 13 --threads 2)
echo "-- (a) ${study[*]}: uninterrupted"
(cd "$tmp" && "$bin" "${study[@]}" --out full >/dev/null 2>"$tmp/full.err") || { cat "$tmp/full.err"; fail "the uninterrupted study failed"; }
part="$tmp/part"
grow=200
for kill_no in 1 2 3; do
  if [[ $kill_no == 1 ]]; then
    (cd "$tmp" && exec "$bin" "${study[@]}" --out part >/dev/null 2>>"$tmp/part.err") &
  else
    (cd "$tmp" && exec "$bin" study --resume part --threads 2 >/dev/null 2>>"$tmp/part.err") &
  fi
  child=$!
  start=$(lines "$part")
  for _ in $(seq 6000); do
    (( $(lines "$part") >= start + grow )) && break
    kill -0 "$child" 2>/dev/null || break
    sleep 0.005
  done
  kill -0 "$child" 2>/dev/null || fail "the study ended before it was killed ($(lines "$part") lines): make it bigger"
  kill -9 "$child"
  wait "$child" 2>/dev/null || true
  child=""
  echo "   killed with SIGKILL at $(lines "$part") lines of records.jsonl ($(tail -c 1 "$part/records.jsonl" | od -An -c | tr -d ' ') at the end)"
done
echo "-- resumed to the end"
(cd "$tmp" && "$bin" study --resume part >/dev/null 2>>"$tmp/part.err") || { cat "$tmp/part.err"; fail "the resume failed"; }
same "$tmp/full" "$part" || fail "the resumed study differs from the uninterrupted one"
no_strays "$part"
echo "   ok: killed three times, resumed, byte-identical, no stray files"

# ---- (b) reproduce on a disk that fills up, then re-run after space is freed
echo "-- (b) reproduce into a tmpfs with 1 MiB free"
mkdir -p "$mnt" "$tmp/normal"
if ! mount -t tmpfs -o size=64m tmpfs "$mnt" 2>"$tmp/mount.err"; then
  echo "SKIPPED: cannot mount a tmpfs ($(cat "$tmp/mount.err")): the disk-full part of the fault run did not run"
  [[ "${ENTROBOT_FAULT_SKIP_OK:-}" == 1 ]] && exit 0
  exit 1
fi
mounted=1
# A filler leaves 1 MiB free (space is freed by deleting it: no remount, which a user
# namespace may not allow).
dd if=/dev/zero of="$mnt/filler" bs=1M count=63 status=none
rep=(reproduce --runs 20 --seed 5 --out res)
set +e
(cd "$mnt" && "$bin" "${rep[@]}" >/dev/null 2>"$tmp/full-disk.err")
rc=$?
set -e
[[ $rc != 0 ]] || fail "reproduce on a full disk exited 0"
[[ $(wc -l <"$tmp/full-disk.err") == 1 ]] || { cat "$tmp/full-disk.err"; fail "not a one-line error"; }
echo "   exit $rc: $(cat "$tmp/full-disk.err")"
[[ $(grep -o 'No space left on device' "$tmp/full-disk.err" | wc -l) == 1 ]] || fail "the error does not say once that the disk is full"
left=$(find "$mnt" -mindepth 1 ! -name filler)
[[ -z "$left" ]] || fail "the full disk holds partial output: $left"
echo "-- space freed (the filler deleted), the same command again"
rm "$mnt/filler"
(cd "$mnt" && "$bin" "${rep[@]}" >/dev/null) || fail "reproduce failed after space was freed"
(cd "$tmp/normal" && "$bin" "${rep[@]}" >/dev/null) || fail "reproduce failed on a normal disk"
same "$tmp/normal/res" "$mnt/res" || fail "the result on the freed disk differs from a normal disk's"
no_strays "$mnt/res"
echo "-- a second result over the first on a full disk: the first stays intact"
# Fill what is left (dd stops at the end of the disk).
dd if=/dev/zero of="$mnt/filler" bs=64k 2>/dev/null || true
set +e
(cd "$mnt" && "$bin" reproduce --runs 20 --seed 6 --out res >/dev/null 2>"$tmp/over.err")
rc=$?
set -e
[[ $rc != 0 ]] || fail "reproduce over an earlier result on a full disk exited 0"
[[ $(wc -l <"$tmp/over.err") == 1 ]] || { cat "$tmp/over.err"; fail "not a one-line error"; }
echo "   exit $rc: $(cat "$tmp/over.err")"
rm "$mnt/filler"
same "$tmp/normal/res" "$mnt/res" || fail "the earlier result was changed by the failed run"
no_strays "$mnt/res"
[[ $(ls -A "$mnt") == res ]] || fail "the disk holds more than the result: $(ls -A "$mnt")"
echo "   ok: no partial output on a full disk, the same command then byte-identical, an earlier result intact"
echo "== fault run passed"
