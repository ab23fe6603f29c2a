#!/usr/bin/env bash
# System tools some tests need, installed from the distribution when missing and possible:
#   tmux       the human-in-the-loop console tests (a terminal to type into)
#   iproute2   the multi-host tests (network namespaces, veth, bridge: the `ip` command)
#   nftables   the multi-host packet-loss tests (the `nft` command)
# Installs only as root with apt-get; otherwise it says which tools are missing and the tests that need
# them skip, naming the reason in pytest's summary. Quick when everything is present. Used by
# `make test` and .ci/run (one script for both).
#
# Usage: setup/system-tools.sh [--check]   (--check: report only, install nothing)
set -euo pipefail
CHECK=0
for arg in "$@"; do
  case "$arg" in
    --check) CHECK=1 ;;
    *) echo "system-tools: unknown option $arg (allowed: --check)" >&2; exit 2 ;;
  esac
done
# command -> Debian package
declare -A PKG=([tmux]=tmux [ip]=iproute2 [nft]=nftables)
missing=()
for cmd in tmux ip nft; do
  command -v "$cmd" >/dev/null 2>&1 || PATH="$PATH:/usr/sbin:/sbin" command -v "$cmd" >/dev/null 2>&1 || missing+=("${PKG[$cmd]}")
done
[ "${#missing[@]}" = 0 ] && exit 0
if [ "$CHECK" = 0 ] && [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
  echo "[setup] installing system tools for the tests: ${missing[*]}"
  if apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null; then
    exit 0
  fi
  echo "[setup] could not install ${missing[*]}; the tests that need them will be skipped" >&2
  exit 0
fi
why="not root or no apt-get"
[ "$CHECK" = 1 ] && why="--check"
echo "[setup] missing system tools: ${missing[*]} (not installed: $why); the tests that need them will be skipped" >&2
