#!/usr/bin/env bash
# The peer comparison (issue 12): builds each peer in a scratch folder, runs the same flock
# size (N = 100 and 1000, n = ceil(0.6 N) neighbours where the peer has the parameter) for a
# fixed number of steps as whole processes, and prints sheep-steps/s for each peer and for
# ours in the same run. Nothing of the peers is copied into this repository.
#
#   benches/peers/run.sh [ELFIQI_GIT_DIR [SHEPHERD_GYM_GIT_DIR]]
#
# ELFIQI_GIT_DIR: a git directory of github.com/Hebaelfiqi/Shepherding (El-Fiqi's C++
# shepherding library; default: the snapshot `fetch` puts at
# /work/.mirror/Hebaelfiqi+Shepherding/repo). SHEPHERD_GYM_GIT_DIR: one of
# github.com/buntyke/shepherd_gym (default /work/.mirror/buntyke+shepherd_gym/repo). Either
# may also be a plain clone (`git clone URL DIR`). Needs g++, bc, python3 (a venv with numpy
# and matplotlib is made for shepherd_gym) and cargo. Environment: PEERS_WORK (scratch
# folder, default /tmp/shepherd-peers), SIZES (default "100 1000"), and the steps per run
# OURS_STEPS_<N>, ELFIQI_STEPS_<N>, GYM_STEPS_<N> (defaults below).
set -euo pipefail

ROOT=$(cd "$(dirname "$0")/../.." && pwd)
ELFIQI=${1:-/work/.mirror/Hebaelfiqi+Shepherding/repo}
GYM=${2:-/work/.mirror/buntyke+shepherd_gym/repo}
WORK=${PEERS_WORK:-/tmp/shepherd-peers}
SIZES=${SIZES-"100 1000"}
OURS_STEPS_100=${OURS_STEPS_100:-20000}
OURS_STEPS_1000=${OURS_STEPS_1000:-300}
ELFIQI_STEPS_100=${ELFIQI_STEPS_100:-1000}
ELFIQI_STEPS_1000=${ELFIQI_STEPS_1000:-20}
GYM_STEPS_100=${GYM_STEPS_100:-200}
GYM_STEPS_1000=${GYM_STEPS_1000:-5}
mkdir -p "$WORK"

# Export the files matching the pathspecs $3... of a git directory (bare or not) into
# $WORK/$2 (only the sources: `fetch`'s snapshots lack some large binary blobs), or copy a work
# tree.
export_tree() {
    local src=$1 dst=$WORK/$2
    shift 2
    rm -rf "$dst"
    mkdir -p "$dst"
    if git -C "$src" rev-parse --git-dir > /dev/null 2>&1; then
        git -C "$src" archive HEAD -- "$@" | tar -x -C "$dst"
        git -C "$src" rev-parse --short HEAD > "$dst/.commit"
    else
        cp -r "$src/." "$dst"
        echo unknown > "$dst/.commit"
    fi
}

# Wall-clock seconds of a command (the whole process); its output goes to $OUT.
OUT=/dev/null
wall() {
    local t0 t1
    t0=$(date +%s.%N)
    "$@" > "$OUT" 2>&1
    t1=$(date +%s.%N)
    echo "$t1 - $t0" | bc -l
}

row() { # name N steps seconds note
    printf '%-14s N=%-5s steps=%-6s %8.3f s  %12.0f sheep-steps/s  %s\n' \
        "$1" "$2" "$3" "$4" "$(echo "$2 * $3 / $4" | bc -l)" "$5"
}

echo "# $(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc) cores, load: $(cut -d' ' -f1-3 /proc/loadavg)"

# --- ours: shepherd-flock's throughput example (the exact step, default parameters) ---------
(cd "$ROOT" && cargo build -q --release -p shepherd-flock --example throughput)
OURS=${CARGO_TARGET_DIR:-$ROOT/target}/release/examples/throughput
OURS_COMMIT=$(git -C "$ROOT" rev-parse --short HEAD)

# --- El-Fiqi's C++ library: its headless Linux target, compiled directly (no cmake needed) --
ELFIQI_BIN=
if export_tree "$ELFIQI" elfiqi 'ShepherdingLibC/*.cpp' 'ShepherdingLibC/*.h' \
    'ShepherdingSimC_V1/*.cpp' 'ShepherdingSimC_V1/*.h' third_party InputFiles/Config.xml \
    InputFiles/VisualizationOptions.xml 2> /dev/null && [ -f "$WORK/elfiqi/ShepherdingSimC_V1/main_headless.cpp" ]; then
    (
        cd "$WORK/elfiqi"
        g++ -O2 -std=c++17 '-D__declspec(x)=' -w \
            -I ShepherdingLibC -I ShepherdingSimC_V1 -I third_party/tinyxml2 \
            ShepherdingLibC/{Agents,Behaviors,Environment,Flock,Modules,SheepAgent,SheepDogAgent,ShepherdingLibC,Terrain,Time,Traits,Utilities,stdafx}.cpp \
            ShepherdingSimC_V1/{Sim,SupportingCalc,CLI,main_headless,ConfigLoaderPortable}.cpp \
            third_party/tinyxml2/tinyxml2.cpp -o shepherd_sim
    ) > "$WORK/elfiqi-build.log" 2>&1 && ELFIQI_BIN=$WORK/elfiqi/shepherd_sim
fi
[ -n "$ELFIQI_BIN" ] || echo "El-Fiqi's library: not built (see $WORK/elfiqi-build.log)"

# Its configuration for N sheep: Strömbom's model (the settings its Config.xml names for it),
# n = ceil(0.6 N) nearest neighbours, r_a = 2, one dog, the flock in a square of side 2·sqrt(N),
# the goal far away, no visualisation; the per-step CSV it always writes goes to /dev/null.
elfiqi_config() { # N steps -> writes run/cfg<N>.xml
    python3 - "$WORK/elfiqi/InputFiles/Config.xml" "$WORK/elfiqi/run/cfg$1.xml" "$1" "$2" <<'PY'
import math, sys, xml.etree.ElementTree as ET
src, dst, n, steps = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
tree = ET.parse(src)
side = int(math.ceil(2 * math.sqrt(n)))
values = {
    "RandomSeed": 1, "Visualisation": 0, "FieldWidth": 2000, "x": 1990, "y": 1990,
    "PaddockON": 0, "GoalRadius": 10, "DrivingPositionEq": 0, "CollectingPositionEq": 0,
    "fNequation": 0, "StallingON": 1, "StallingDistance": 6, "CircularPathPlanningON": 0,
    "SheepNeignborhoodSelection": 0, "ForceRegulated": 0, "N": n, "M": 1, "R_pi_beta": 65,
    "Ra_pi_pi": 2, "card_Omega_pi_pi": math.ceil(0.6 * n), "card_Omega_beta_pi": n,
    "SheepInitializationStartingX": 1000, "SheepInitializationStartingY": 1000,
    "SheepInitializationXRange": side, "SheepInitializationYRange": side,
    "SheepInitializationPattern": "P1",
    "SheepDogInitializationStartingX": 1000 + side + 10,
    "SheepDogInitializationStartingY": 1000, "SheepDogInitializationXRange": 1,
    "SheepDogInitializationYRange": 1, "maximumSteps": steps, "Density": 0.0,
}
for el in tree.iter():
    if el.tag in values:
        el.text = str(values[el.tag])
tree.write(dst)
PY
}

# --- shepherd_gym: its simulator class (shepherd_gym/shepherd_sim.py), numpy -------------------
GYM_PY=
if export_tree "$GYM" gym shepherd_gym 2> /dev/null && [ -f "$WORK/gym/shepherd_gym/shepherd_sim.py" ]; then
    if [ ! -x "$WORK/venv/bin/python" ]; then
        python3 -m venv "$WORK/venv" && "$WORK/venv/bin/pip" install -q numpy matplotlib \
            > "$WORK/venv.log" 2>&1 || true
    fi
    "$WORK/venv/bin/python" -c 'import numpy, matplotlib' 2> /dev/null && GYM_PY=$WORK/venv/bin/python
fi
[ -n "$GYM_PY" ] || echo "shepherd_gym: not runnable (see $WORK/venv.log)"
# One process: N sheep, STEPS steps of its dog heuristic and sheep update (its own loop body
# without the stopping test, so every run does all the steps). Its sheep are attracted to the
# centre of mass of the whole flock: it has no neighbour count.
cat > "$WORK/gym_steps.py" <<'PY'
import importlib.util, sys
import matplotlib
matplotlib.use("Agg")
spec = importlib.util.spec_from_file_location("shepherd_sim", sys.argv[1])
mod = importlib.util.module_from_spec(spec)
spec.loader.exec_module(mod)
import numpy as np
np.random.seed(1)
sim = mod.ShepherdSim(num_sheep=int(sys.argv[2]))
for _ in range(int(sys.argv[3])):
    sim.dog_heuristic_model()
    sim.update_environment()
PY

for N in $SIZES; do
    s=OURS_STEPS_$N; steps=${!s:-100}
    row "ours" "$N" "$steps" "$(wall "$OURS" "$N" "$steps")" "shepherd-flock $OURS_COMMIT, examples/throughput.rs"
    if [ -n "$ELFIQI_BIN" ]; then
        s=ELFIQI_STEPS_$N; steps=${!s:-10}
        mkdir -p "$WORK/elfiqi/run"
        elfiqi_config "$N" "$steps"
        for f in OutPutData.csv OutPutDataHeader.csv RunConfigurationSaved.txt CompletionTimeOnly.txt StaticObstaclesOutputFile.csv; do
            ln -sf /dev/null "$WORK/elfiqi/run/cfg${N}_$f"
        done
        OUT=$WORK/elfiqi/run/stdout$N.txt
        secs=$(cd "$WORK/elfiqi/run" && wall "$ELFIQI_BIN" "cfg$N.xml")
        OUT=/dev/null
        # It prints one '*' per step: the steps it really ran (it stops early at the goal).
        ran=$(tr -cd '*' < "$WORK/elfiqi/run/stdout$N.txt" | wc -c)
        row "El-Fiqi C++" "$N" "$ran" "$secs" \
            "Hebaelfiqi/Shepherding $(cat "$WORK/elfiqi/.commit"), g++ -O2, n = ceil(0.6 N)"
    fi
    if [ -n "$GYM_PY" ]; then
        s=GYM_STEPS_$N; steps=${!s:-5}
        row "shepherd_gym" "$N" "$steps" \
            "$(wall "$GYM_PY" "$WORK/gym_steps.py" "$WORK/gym/shepherd_gym/shepherd_sim.py" "$N" "$steps")" \
            "buntyke/shepherd_gym $(cat "$WORK/gym/.commit"), numpy $("$GYM_PY" -c 'import numpy; print(numpy.__version__)'), whole-flock centre"
    fi
done
echo "# load after: $(cut -d' ' -f1-3 /proc/loadavg)"
