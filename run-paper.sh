#!/usr/bin/env bash
# Builds the FMUs and reproduces the paper's scenarios: in fmpy with the three
# FMUs (plots in dist/plots/), and with the native runner (tables on stdout,
# CSV and JSON per run in dist/paper/). The CSVs keep every 10th step (about
# 20 MB in all).
#
#   ./run-paper.sh                  the host's FMUs (linux64), the nine runs of 100 s
#   ./run-paper.sh --full           every one of the 100 001 rows per CSV (180 MB)
#   ./run-paper.sh --all-platforms  the FMUs for every platform (cross toolchains, Wine and
#                                   qemu are installed; much longer on a fresh machine)
#   ./run-paper.sh --smoke          2 s of each run, into dist/smoke/ (what ./run-tests.sh checks)
#
# Then the Panda's joint-space and task-space experiments (docs/panda.md),
# natively, into dist/panda/ and dist/panda-cartesian/, with their plots, and
# their SSP packages in fmpy (dist/panda-ssp/); and the pose experiment
# (docs/results.md) into dist/panda-pose/.
set -euo pipefail
cd "$(dirname "$0")"
every=10 t_end=100 out=dist platforms=linux64
for arg in "$@"; do
    case "$arg" in
        --full) every=1 ;;
        --smoke) t_end=2 out=dist/smoke every=1 ;;
        --all-platforms) platforms="" ;;
        *)
            echo "run-paper.sh: unknown option $arg (--full, --smoke, --all-platforms)" >&2
            exit 2
            ;;
    esac
done
if [ -n "$platforms" ]; then export SETUP_CROSS=0; fi
export SETUP_TESTS=0
source scripts/setup.sh

cargo run --release --locked -p fmu-build -- --out "$out" ${platforms:+--platforms "$platforms"}
./target/release/tank-impedance paper --out "$out/paper" --csv-every "$every" --t-end "$t_end"
FMU_DIR="$out" .venv/bin/python examples/paper_scenarios.py --out "$out/plots" --t-end "$t_end"

# The Panda (docs/panda.md), natively: the three controllers, the model from
# the inputs and frozen at the start pose, no payload and an unknown 1 kg
# one. In joint space 10 s (2 s with --smoke), in task space always 10 s
# (it presses on the table at 3 s and gets its new goal at 7 s).
panda_end=$([ "$t_end" = 100 ] && echo 10 || echo "$t_end")
for experiment in panda-joints panda-cartesian; do
    dir=$([ "$experiment" = panda-joints ] && echo panda || echo panda-cartesian)
    end=$([ "$experiment" = panda-joints ] && echo "$panda_end" || echo 10)
    for c in conventional quadratic exponential; do
        # the parameter sets, declared once (sim::panda::SETS)
        while read -r _set source_flag payload model; do
            name="$out/$dir/$c-$model-payload$payload"
            ./target/release/tank-impedance simulate --controller "$c" --scenario "$experiment" \
                --robot-model "$source_flag" --payload "$payload" --model-error-gain 0.5 \
                --t-end "$end" --csv "$name.csv" --json "$name.json"
        done < <(./target/release/tank-impedance sets)
    done
done
.venv/bin/python examples/panda_plots.py --csv "$out" --out "$out/plots"
# The pose impedance (docs/results.md): 10 s, the tank and the conventional
# controller, no payload and an unknown 1 kg one; it prints the table
./target/release/tank-impedance pose --out "$out/panda-pose"
.venv/bin/python examples/panda_pose_plots.py --csv "$out/panda-pose" --out "$out/plots"
# ... and the same as SSP packages in fmpy: every parameter set of
# PandaJointExperiment.ssp, PandaCartesianExperiment.ssp and
# PandaPoseExperiment.ssp against the native runs above, bit for bit (it
# exits 1 where not)
.venv/bin/python examples/panda_ssp.py --dist "$out" --out "$out/panda-ssp"
