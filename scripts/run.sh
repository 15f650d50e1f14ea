#!/usr/bin/env bash
# The run command: installs what is missing, builds, and runs the main job with no hardware and no servers: the
# mimic-grasping demo (the handler tool's firmware in simavr, tracker-sim, graspd, a scripted operator, the thesis'
# pipeline, a selection over HTTP), then the plugins found and checked, the sample demonstrations validated,
# post-processed and selected from. Outputs go to build/examples/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
scripts/install-deps.sh
scripts/build.sh build --target grasp_runtime >/dev/null
grasp=build/bin/grasp
sample=examples/postprocess/support_bracket

# At a terminal the demo serves its web GUI: teaching starts once the printed address is open in a browser, and
# graspd stays up afterwards until Ctrl-C, which ends the GUI and lets the run go on.
serve=()
if [ -t 0 ] && [ -t 1 ]; then serve=(--serve); fi
echo "== the demo: teach grasps by demonstration, post-process them, and let a robot ask graspd for one"
echo "   (open the GUI address it prints to watch the teaching session in a browser)"
"$grasp" demo --keep build/examples/demo "${serve[@]}"
echo
echo "== plugins found beside grasp (each probed in a child process)"
"$grasp" plugins list
echo
echo "== conformance of the built-in plugins"
"$grasp" conformance build/lib/grasp/plugins/*.so | grep -E "PASSED|FAILED"
echo
echo "== the sample demonstrations: validated against the standard and the registry"
"$grasp" dataset validate "$sample"/file_0.yaml "$sample"/file_1.yaml
echo
mkdir -p build/examples
echo "== the thesis' pipeline (Snippet 4.5): load, remove duplicates, add the 180 degree TCP twins"
"$grasp" postprocess examples/postprocess/snippet_4_5.yaml --output build/examples/snippet_4_5.output.yaml
echo
echo "== both operators' demonstrations: load, filter, TCP twin, object twin, filter again"
"$grasp" postprocess examples/postprocess/two_operators.yaml --output build/examples/support_bracket.yaml \
  --log build/examples/support_bracket.log
"$grasp" dataset info build/examples/support_bracket.yaml
echo
echo "== run-time selection (thesis 4.2): Snippet 4.11 (depth, roll, joints on a UR5) on the sample demonstrations"
"$grasp" select --cascade examples/selection/snippet_4_11.yaml --dataset "$sample"/file_0.yaml \
  --object-pose "0.5 0 0.02 0 0 0 1" --tcp-pose "0.4 0.1 0.4 1 0 0 0"
echo
echo "== all ten heuristics on the post-processed dataset, with the bracket's model and a table-top scene cloud"
"$grasp" select --cascade examples/selection/every_heuristic.yaml --dataset build/examples/support_bracket.yaml \
  --object-pose "0.5 0 0.02 0 0 0 1" --tcp-pose "0.4 0.1 0.4 1 0 0 0" --frame picking_box_center="0.5 0 0 0 0 0 1" \
  --model examples/selection/support_bracket.stl --model-scale 0.1 --cloud examples/selection/table_scene.pcd
echo
echo "== the evaluation standard in physics: the grasps the demo taught, judged in MuJoCo"
"$grasp" evaluate configs/evaluation/demo_taught_2f140.yaml --dataset build/examples/demo/postprocessed.yaml \
  --trials 2 --report build/examples/demo.evaluation
echo
echo "== the rod's antipodal grasps for a 2F-85, synthesised (timed: Offline-GPT), then judged"
"$grasp" evaluate configs/evaluation/rod_2f85_antipodal.yaml --trials 2 --report build/examples/rod_2f85.evaluation
echo
echo "== browse a dataset in the web GUI (serves until Ctrl-C):"
echo "   $grasp view build/examples/demo/postprocessed.yaml --mesh configs/scenes/support_bracket_table/support_bracket.stl \\"
echo "     --mesh-scale 0.1 --gripper configs/grippers/robotiq_2f_140.yaml"
echo "   or open build/examples/demo/postprocessed.html (the pipeline's VIEWER page: no server needed)"
