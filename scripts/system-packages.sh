#!/usr/bin/env bash
# The Debian packages the test suite needs besides Python, installed when missing:
# poppler-utils (pdftotext, pdfinfo, pdffonts, pdftoppm: the report tests read the PDF),
# chromium (the HTML report opened in a real browser, driven by Playwright with
# executable_path=/usr/bin/chromium) and libharfbuzz-subset0 (WeasyPrint subsets the
# PDF's fonts with it; without it WeasyPrint falls back to fontTools, ten times slower,
# and warns that a later version will require it). Run by `make test` and so by `.ci/run`.
#
# Installs with apt-get as root, or with sudo when it needs no password. Otherwise it
# says what is missing and how to install it, and carries on: the tests that need a
# missing tool skip, except with CI=true, where this script fails instead.
set -euo pipefail

missing=()
command -v pdftotext >/dev/null 2>&1 || missing+=(poppler-utils)
command -v chromium >/dev/null 2>&1 || command -v chromium-browser >/dev/null 2>&1 \
    || missing+=(chromium)
ldconfig=$(command -v ldconfig || echo /sbin/ldconfig)
[[ $("$ldconfig" -p 2>/dev/null) == *libharfbuzz-subset.so.0* ]] || missing+=(libharfbuzz-subset0)
((${#missing[@]})) || exit 0

if [[ $(id -u) -eq 0 ]]; then
    sudo=()
elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
    sudo=(sudo -n)
else
    sudo=(none)
fi
if [[ ${sudo[0]:-} != none ]] && command -v apt-get >/dev/null 2>&1; then
    echo "installing the Debian packages the tests need: ${missing[*]}"
    "${sudo[@]}" apt-get update
    "${sudo[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
    exit 0
fi

echo "missing Debian packages for the tests: ${missing[*]}" >&2
echo "  install them with: sudo apt-get install ${missing[*]}" >&2
if [[ ${CI:-} == true ]]; then
    exit 1
fi
echo "  (the tests that need them are skipped)" >&2
