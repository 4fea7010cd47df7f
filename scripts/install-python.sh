#!/usr/bin/env bash
# Builds the Python module (TREMOR_PYTHON, optimised, in build-python/) and installs the package
# `tremor` for Debian's interpreter, /usr/bin/python3, into its site-packages (as root:
# /usr/local/lib/python3.X/dist-packages). SITE=DIR installs it into DIR instead (a folder to put
# on PYTHONPATH). Installs the dependencies first. Then, from the project's root:
#   python3 -c "import tremor; print(tremor.load_model('problems/models/corie2019_default.json'))"
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
site=()
if [ -n "${SITE:-}" ]; then site=(-DTREMOR_PYTHON_INSTALL_DIR="$(realpath -m "$SITE")"); fi
scripts/configure.sh build-python -DCMAKE_BUILD_TYPE=Release -DTREMOR_PYTHON=ON -DTREMOR_BUILD_TESTS=OFF -DTREMOR_BUILD_BENCHMARKS=OFF "${site[@]}"
cmake --build build-python -j2 --target tremor_python
cmake --install build-python --component python | sed 's/^/install-python: /'
cache() { grep "^$1:" build-python/CMakeCache.txt | cut -d= -f2-; }
echo "install-python: installed the package tremor into $(cache TREMOR_PYTHON_INSTALL_DIR) for $(cache PYTHON_EXECUTABLE)"
