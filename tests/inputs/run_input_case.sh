#!/usr/bin/env bash
# Runs one malformed invocation and checks that it is refused cleanly:
#   exit status 2; exactly one non-empty line on stderr, matching MESSAGE (an extended regex naming
#   the key or flag and the problem); nothing on stdout when STDOUT_EMPTY=1; nothing written in the
#   fresh working directory WORK (so no results/ either).
# Usage: run_input_case.sh WORK MESSAGE STDOUT_EMPTY EXE [ARGS...]
#   In ARGS, <GARBAGE> becomes non-UTF-8 bytes, <EMPTY> an empty argument, <WORK> the working
#   directory, <SRC> this folder.
set -u
work=$1 message=$2 stdout_empty=$3 exe=$4
shift 4
src=$(cd "$(dirname "$0")" && pwd)
garbage=$'\xc8\xc9\xff\xfe\x01\x02\x7f'
args=()
for a in "$@"; do
  a=${a//<GARBAGE>/$garbage}
  a=${a//<WORK>/$work}
  a=${a//<SRC>/$src}
  a=${a//<EMPTY>/}
  args+=("$a")
done
rm -rf "$work" && mkdir -p "$work" || exit 1
out=$(mktemp) err=$(mktemp)
trap 'rm -f "$out" "$err"' EXIT
(cd "$work" && timeout 120 "$exe" "${args[@]}" >"$out" 2>"$err" </dev/null)
rc=$?
fail=0
problem() { echo "FAIL: $*"; fail=1; }
[[ $rc -eq 2 ]] || problem "expected exit status 2, got $rc"
if [[ $stdout_empty == 1 && -s $out ]]; then problem "expected nothing on stdout, got: $(head -c 2000 "$out")"; fi
lines=$(wc -l <"$err")
if [[ ! -s $err ]]; then problem "expected one message on stderr, got none"
elif [[ $lines -ne 1 || $(tail -c 1 "$err" | od -An -c | tr -d ' ') != '\n' ]]; then
  problem "expected exactly one line on stderr, got $lines:"; head -c 4000 "$err"
fi
grep -Eq -- "$message" "$err" || problem "stderr does not match '$message': $(head -c 2000 "$err")"
written=$(find "$work" -mindepth 1 | head -20)
[[ -z $written ]] || problem "the refused run wrote into its working directory: $written"
if ((fail)); then echo "command: $exe ${args[*]}"; exit 1; fi
rm -rf "$work"
echo "refused as expected: $(cat "$err")"
