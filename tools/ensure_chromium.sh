#!/usr/bin/env bash
# Make sure the system's Chromium is at /usr/bin/chromium for `make test-browser` (tests_browser/): install the
# Debian package with apt-get when it is absent. Playwright's own browser download is not used (not reachable on
# closed networks; `playwright install` is never called). Fails loudly, with the reason, when it cannot install:
# the browser test must never pass or skip silently for want of a browser.
set -uo pipefail
CHROMIUM=/usr/bin/chromium

fail() {
    echo "make test-browser: FAILED: Chromium is not installed at $CHROMIUM and cannot be installed: $*" >&2
    echo "  install it by hand (Debian/Ubuntu: apt-get install chromium) and run make test-browser again" >&2
    exit 1
}

if [ -x "$CHROMIUM" ]; then
    "$CHROMIUM" --headless --no-sandbox --version >/dev/null 2>&1 || fail "$CHROMIUM is there but does not run"
    exit 0
fi
command -v apt-get >/dev/null 2>&1 || fail "no apt-get on this system (the test uses the Debian package chromium)"
if [ "$(id -u)" -eq 0 ]; then
    SUDO=()
elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
    SUDO=(sudo -n)
else
    fail "apt-get needs root: run as root or with password-less sudo"
fi
echo "make test-browser: $CHROMIUM absent, installing the Debian package chromium with apt-get"
export DEBIAN_FRONTEND=noninteractive
# chromium's only Recommends is chromium-sandbox, not needed: the test runs it with --no-sandbox
"${SUDO[@]}" apt-get update -q >/dev/null || fail "apt-get update failed (no network or package mirror?)"
"${SUDO[@]}" apt-get install -y -q --no-install-recommends chromium >/dev/null ||
    fail "apt-get install chromium failed (see the messages above)"
[ -x "$CHROMIUM" ] || fail "apt-get installed chromium but $CHROMIUM is missing"
"$CHROMIUM" --headless --no-sandbox --version >/dev/null 2>&1 || fail "$CHROMIUM was installed but does not run"
echo "make test-browser: installed $("$CHROMIUM" --version 2>/dev/null)"
