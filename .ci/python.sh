#!/usr/bin/env bash
# CI for the Python package (crates/shepherd-py, issue 11): a throw-away virtual environment,
# maturin / numpy / gymnasium / pettingzoo / pytest / mypy (stubtest checks the .pyi) from PyPI, the package
# installed from the repository with
# the README's command (`pip install ./crates/shepherd-py`), then pytest and the examples.
# The bit-identity tests run the `shepherd` binary `cargo test --workspace` built
# ($CARGO_TARGET_DIR or target/debug); SHEPHERD_REQUIRE_CLI=1 makes its absence a failure.
# Run alone: bash .ci/python.sh
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
t0=$(date +%s)
if ! python3 -m venv "$dir/venv" 2>/dev/null; then
  apt-get update -qq && apt-get install -y -qq python3-venv
  python3 -m venv "$dir/venv"
fi
py=$dir/venv/bin/python
# Within the major versions tested (2026-12-22: maturin 1.16, numpy 2.4, gymnasium 1.4,
# pettingzoo 1.28, pytest 9.2), so that a new major release on PyPI cannot break CI unannounced.
"$py" -m pip install -q --disable-pip-version-check "maturin>=1.5,<2" "numpy>=1.21,<3" \
  "gymnasium>=1.1,<2" "pettingzoo>=1.24,<2" "pytest>=7,<10" "mypy>=1,<3"
t1=$(date +%s)
"$py" -m pip install -q --disable-pip-version-check ./crates/shepherd-py
t2=$(date +%s)
# From outside the crate, so that `import shepherd` is the installed package.
cd "$dir"
"$py" -c "import shepherd; print('import shepherd', shepherd.__version__)"
SHEPHERD_REQUIRE_CLI=1 "$py" -m pytest -q -p no:cacheprovider "$ROOT/crates/shepherd-py/tests"
"$py" "$ROOT/examples/python/random_agent.py" --episodes 1 --max-steps 200
"$py" "$ROOT/examples/python/unswdst_from_python.py" --n 20
t3=$(date +%s)
echo "python: venv + PyPI packages $((t1 - t0)) s, pip install ./crates/shepherd-py $((t2 - t1)) s, pytest + examples $((t3 - t2)) s"
