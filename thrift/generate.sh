#!/usr/bin/env bash
# The one way to regenerate src/MMIStandard/Generated/ from the IDL in this folder.
#
#   thrift/generate.sh            regenerate into src/MMIStandard/Generated/
#   thrift/generate.sh DIR        generate into DIR instead (used by .ci/run's drift check)
#
# Needs Debian's Thrift compiler 0.17 (apt-get install thrift-compiler) and python3.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
target="${1:-$here/../src/MMIStandard/Generated}"

if ! command -v thrift >/dev/null 2>&1; then
  echo "generate.sh: the Thrift compiler is missing; install it with: apt-get install -y thrift-compiler" >&2
  exit 1
fi
version="$(thrift --version | awk '{print $3}')"
case "$version" in
  0.17.*) ;;
  *) echo "generate.sh: expected Thrift compiler 0.17.x (Debian), found $version; output would differ" >&2; exit 1 ;;
esac

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# -r follows the includes of mmi.thrift, which includes every other file of the standard.
thrift -r --gen netstd:no_deepcopy -out "$work" "$here/mmi.thrift"
# netstd emits only asynchronous service interfaces; MMU code is written against synchronous ones.
python3 "$here/gen_sync_interfaces.py" "$work/MMIStandard"

rm -rf "$target"
mkdir -p "$target"
cp "$work"/MMIStandard/*.cs "$target"/
echo "generated $(ls "$target" | wc -l) files into $target"
