#!/usr/bin/env bash
# The installation as another project and another machine meet it: `cmake --install` into a fresh
# staging prefix; a consumer project (consumer/) configured with find_package(icub_forcesim),
# linking the estimator alone, checks a static estimate against hand statics and links no MuJoCo,
# OSMesa or libav; the install tree moved to another folder runs the default scenario and an
# offline estimation from its own data, with no variable pointing at them.
#   tests/install/install_test.sh <build folder>
set -euo pipefail
build="$(cd "$1" && pwd)"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
unset ICUB_FORCESIM_DATA_DIR

cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
test -f "$work/prefix/lib/cmake/icub_forcesim/icub_forcesimConfig.cmake"
test -f "$work/prefix/lib/cmake/icub_forcesim/icub_forcesimConfigVersion.cmake"
test -f "$work/prefix/include/icub_forcesim/estimator/eog_model.h"

cmake -S "$here/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > "$work/consumer.log"
cmake --build "$work/consumer" > "$work/consumer_build.log"
"$work/consumer/static_estimate"
if ldd "$work/consumer/static_estimate" | grep -E 'mujoco|OSMesa|avcodec|avformat|png'; then
  echo "install_test: the estimator's consumer links the simulator or the renderer" >&2
  exit 1
fi

mv "$work/prefix" "$work/moved"
cd "$work"  # not the source folder
"$work/moved/bin/icub_forcesim_run" run --duration 0.05 --no-video --no-plots -q -o "$work/runs" > "$work/run.txt"
grep -q "^scene           $work/moved/share/icub_forcesim/models/icub_mjcf/scene.xml" "$work/run.txt"
"$work/moved/bin/icub_forcesim_run" offline "$work/runs/left_arm_push/sensors.csv" --no-plots -o "$work/off" > "$work/off.txt"
grep -q "model $work/moved/share/icub_forcesim/models/icub_urdf/icub.urdf" "$work/off.txt"
if [ -d "$work/moved/lib/python3/dist-packages/icub_forcesim" ]; then  # built with the Python module
  PYTHONPATH="$work/moved/lib/python3/dist-packages" /usr/bin/python3 -c "
import icub_forcesim as ifs
s = ifs.Session(ifs.default_scenario({'duration': 0.01}))
s.step(10)
assert s.finished and s.truth()['q'].shape == (32,)
assert ifs.load_scenario('$work/moved/share/icub_forcesim/scenarios/crawl.yaml').scene_file.startswith('$work/moved/')"
fi
echo "install_test: installed, consumed, moved and run from $work/moved"
