#!/usr/bin/env bash
# expect_exit.sh CODE MESSAGE COMMAND [ARG]...: runs COMMAND and passes when it exits with exactly
# CODE (a signal is a failure, whatever CODE says) and its stderr contains MESSAGE (a fixed string).
set -u
want=$1 msg=$2
shift 2
err=$("$@" 2>&1 >/dev/null)
rc=$?
printf '%s\n' "$err"
if [ "$rc" -ne "$want" ]; then
  echo "expect_exit: exit code $rc, expected $want: $*" >&2
  exit 1
fi
case "$err" in
  *"$msg"*) ;;
  *) echo "expect_exit: stderr lacks '$msg'" >&2; exit 1 ;;
esac
