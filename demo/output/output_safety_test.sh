#!/usr/bin/env bash
# Outputs that never lie, tried as they fail in use (run by ctest, see demo/CMakeLists.txt):
#   output_safety_test.sh MODE SIM DEMO SCENARIO OUT
# MODE is one of
#   full-disk      avalon-sim writes its telemetry to /dev/full: exit status 2, a message naming
#                  /dev/full and the reason;
#   unwritable     avalon-sim and avalon-demo given an output folder that cannot hold a file:
#                  exit status 2, the path in the message, nothing written;
#   file-limit     a disk that fills up mid-run (the file-size limit of ulimit -f, with SIGXFSZ
#                  ignored so that the write fails with EFBIG as on a full disk): exit status 2, and
#                  neither a partial file under a final name nor a temporary left behind;
#   video-fails    avalon-demo whose ffmpeg cannot finish the video (the same limit): exit status 2,
#                  and no "video: ..." line as if it had been written;
#   complete       a run that succeeds leaves its outputs under their names, and no temporary.
set -uo pipefail
mode=$1 sim=$2 demo=$3 scenario=$4 out=$5
rm -rf "$out" && mkdir -p "$out"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
expect_status() {  # expected actual what
  [[ $2 == "$1" ]] || fail "$3: exit status $2, expected $1"
}
expect_in() {  # needle haystack what
  [[ $2 == *"$1"* ]] || fail "$3: the message does not contain '$1': $2"
}
no_partials() {  # folder
  local left
  left=$(find "$1" -name '.*.partial*' 2>/dev/null)
  [[ -z $left ]] || fail "temporary files left behind: $left"
}

case "$mode" in
  full-disk)
    err=$("$sim" "$scenario" --duration 2 --quiet --telemetry /dev/full 2>&1 >/dev/null)
    expect_status 2 $? "telemetry to /dev/full"
    expect_in "/dev/full: writing failed (No space left on device)" "$err" "telemetry to /dev/full"
    [[ -c /dev/full ]] || fail "/dev/full is no longer a device"
    ;;
  unwritable)
    touch "$out/not-a-folder"
    err=$("$sim" "$scenario" --duration 2 --quiet --telemetry "$out/not-a-folder/t.csv" \
      --summary "$out/not-a-folder/s.txt" 2>&1 >/dev/null)
    expect_status 2 $? "avalon-sim, folder that is a file"
    expect_in "$out/not-a-folder/t.csv: cannot create the file (Not a directory)" "$err" \
      "avalon-sim, folder that is a file"
    err=$("$sim" "$scenario" --duration 2 --quiet --telemetry /proc/avalon-telemetry.csv 2>&1 \
      >/dev/null)
    expect_status 2 $? "avalon-sim, /proc"
    expect_in "/proc/avalon-telemetry.csv: cannot create the file" "$err" "avalon-sim, /proc"
    if [[ $(id -u) != 0 ]]; then  # root writes into a read-only folder regardless
      mkdir -p "$out/read-only" && chmod 555 "$out/read-only"
      err=$("$sim" "$scenario" --duration 2 --quiet --telemetry "$out/read-only/t.csv" 2>&1 \
        >/dev/null)
      expect_status 2 $? "avalon-sim, read-only folder"
      expect_in "Permission denied" "$err" "avalon-sim, read-only folder"
      chmod 755 "$out/read-only"
    fi
    err=$("$demo" --headless --no-video --quiet --duration 2 --scenario "$scenario" \
      --output-dir "$out/not-a-folder/demo" 2>&1 >/dev/null)
    expect_status 2 $? "avalon-demo, folder under a file"
    expect_in "$out/not-a-folder/demo" "$err" "avalon-demo, folder under a file"
    [[ ! -e "$out/not-a-folder/t.csv" ]] || fail "a file appeared under a file"
    no_partials "$out"
    ;;
  file-limit)
    # 8 KiB: the header and a few dozen rows of telemetry; 5 s of it are some 50 rows.
    err=$(bash -c 'trap "" XFSZ; ulimit -f 8; exec "$@"' limit "$sim" "$scenario" --duration 5 \
      --quiet --telemetry "$out/telemetry.csv" --summary "$out/summary.txt" 2>&1 >/dev/null)
    expect_status 2 $? "avalon-sim, disk full mid-run"
    expect_in "$out/telemetry.csv: writing failed (File too large)" "$err" \
      "avalon-sim, disk full mid-run"
    [[ ! -e "$out/telemetry.csv" ]] || fail "a partial telemetry.csv is under its final name"
    [[ ! -e "$out/summary.txt" ]] || fail "a summary was written for a run whose telemetry failed"
    no_partials "$out"
    ;;
  video-fails)
    if ! command -v ffmpeg >/dev/null; then
      echo "SKIPPED: ffmpeg is not installed, so the demo writes PNG frames, not a video"
      exit 0
    fi
    # 1 KiB: less than an MP4's header, so ffmpeg fails; the telemetry fails too if it gets there.
    err=$(bash -c 'trap "" XFSZ; ulimit -f 1; exec "$@"' limit "$demo" --headless --quiet \
      --duration 2 --width 160 --height 96 --fps 10 --scenario "$scenario" --output-dir "$out" \
      2>&1 >/dev/null)
    expect_status 2 $? "avalon-demo, video that cannot be written"
    expect_in "docking.mp4" "$err" "avalon-demo, video that cannot be written"
    [[ $err != *"video:"* ]] || fail "a failed video is reported as written: $err"
    for f in docking.mp4 telemetry.csv summary.txt; do
      [[ ! -e "$out/$f" ]] || fail "$f is under its final name after a failed run"
    done
    no_partials "$out"
    ;;
  complete)
    "$sim" "$scenario" --duration 2 --quiet --telemetry "$out/telemetry.csv" \
      --summary "$out/summary.txt"
    status=$?
    [[ $status == 0 || $status == 1 ]] || fail "avalon-sim: exit status $status"
    [[ -s "$out/telemetry.csv" && -s "$out/summary.txt" ]] || fail "avalon-sim wrote no outputs"
    rows=$(wc -l <"$out/telemetry.csv")
    [[ $rows -ge 20 ]] || fail "2 s of telemetry at 0.1 s has $rows lines"
    no_partials "$out"
    ;;
  *)
    echo "unknown mode $mode" >&2
    exit 2
    ;;
esac
if [[ $failures -ne 0 ]]; then
  echo "$mode: $failures check(s) failed"
  exit 1
fi
echo "$mode: outputs are complete or absent, and failures are reported with exit status 2"
