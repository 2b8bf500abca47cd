#!/usr/bin/env bash
# Writes the wire vectors' .bin files from testdata/wire-vectors/*.json with the official Python Thrift library,
# from Python code that `thrift --gen py` generates from thrift/*.thrift (see generate.py).
#
#   tools/wire-vectors/generate.sh              rewrite the committed .bin files in testdata/wire-vectors/
#   tools/wire-vectors/generate.sh --out DIR    write them into DIR instead (used by .ci/run's vector check)
#
# Needs the Thrift compiler and Debian's Python Thrift library: apt-get install -y thrift-compiler python3-thrift.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# Debian's python3-thrift lives in the system interpreter; a python3 earlier on PATH (pyenv, a venv) may not have it.
python=/usr/bin/python3
[ -x "$python" ] || python=python3
# The generated modules are imported from a temporary folder; no __pycache__ is left in the repository.
PYTHONDONTWRITEBYTECODE=1 exec "$python" "$here/generate.py" "$@"
