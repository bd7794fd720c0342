#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Browser tests of the report page: writes the pages, then drives headless Chromium over them.
#   tests/browser/run.sh --choreoseg BUILD/choreoseg --fixture BUILD/.../choreoseg_report_fixture [--out DIR]
# Installs chromium (as root, with apt) and playwright-core (npm ci) when missing; where it
# cannot, it prints "browser tests skipped: <why>" and exits 0.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)

choreoseg="" fixture="" out=""
while (($#)); do
  case "$1" in
    --choreoseg) choreoseg=$2; shift 2 ;;
    --fixture) fixture=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) echo "run.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
[[ -x "$fixture" ]] || { echo "run.sh: --fixture must name the built choreoseg_report_fixture" >&2; exit 2; }

skip() { echo "browser tests skipped: $*"; exit 0; }

chromium=${CHOREOSEG_CHROMIUM:-/usr/bin/chromium}
if [[ ! -x "$chromium" ]]; then
  if [[ $(id -u) -eq 0 ]] && command -v apt-get >/dev/null; then
    echo "run.sh: installing chromium" >&2
    { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends chromium; } >&2 \
      || skip "chromium could not be installed"
  else
    skip "no chromium at $chromium, and not root to install it"
  fi
  [[ -x "$chromium" ]] || skip "chromium installed but not at $chromium"
fi
command -v node >/dev/null || skip "node is not installed"
if [[ ! -f "$here/node_modules/playwright-core/package.json" ]]; then
  (cd "$here" && npm ci --no-audit --no-fund --loglevel=error >&2) || skip "npm ci failed (is the npm registry reachable?)"
fi

if [[ -z "$out" ]]; then out=$(mktemp -d); trap 'rm -rf "$out"' EXIT; fi
mkdir -p "$out"
pages=()

"$fixture" "$out"
joints=$(node -e 'console.log(JSON.parse(require("fs").readFileSync(process.argv[1])).joints)' "$out/fixture.expect.json")
pages+=("{\"name\":\"fixture\",\"html\":\"$out/fixture.html\",\"expect\":\"$out/fixture.expect.json\",\"joints\":$joints}")

# A BVH's joint count, counted from the file itself: ROOT and JOINT lines (End Sites are not joints).
bvh_joints() { grep -cE '^\s*(ROOT|JOINT)\s' "$1"; }

# The generated sample, through the real pipeline: `segment` gives the JSON, `report` the page.
sample="$root/data/sample"
if [[ -n "$choreoseg" && -f "$sample/dance.bvh" && -f "$sample/song.wav" ]]; then
  cp "$sample/song.wav" "$out/song.wav"
  # The sample's truth says where mocap frame 0 sits on the song's clock.
  clock=(); truth=()
  if [[ -f "$sample/truth.json" ]]; then
    truth=(--truth "$sample/truth.json")
    clock=(--offset "$(node -e 'console.log(JSON.parse(require("fs").readFileSync(process.argv[1])).offset_s || 0)' "$sample/truth.json")")
  fi
  if "$choreoseg" segment "$sample/dance.bvh" --audio "$sample/song.wav" "${clock[@]}" -o "$out/sample.json" 2>"$out/sample.err" &&
     "$choreoseg" report "$sample/dance.bvh" --audio "$out/song.wav" "${clock[@]}" "${truth[@]}" -o "$out/sample.html" 2>>"$out/sample.err"; then
    pages+=("{\"name\":\"sample\",\"html\":\"$out/sample.html\",\"expect\":\"$out/sample.json\",\"joints\":$(bvh_joints "$sample/dance.bvh")}")
    # The same page with the song inside it: the data: URI must play under the page's CSP.
    if "$choreoseg" report "$sample/dance.bvh" --audio "$sample/song.wav" "${clock[@]}" --embed-audio \
         --segments "$out/sample.json" -o "$out/sample-embedded.html" 2>>"$out/sample.err"; then
      pages+=("{\"name\":\"sample-embedded\",\"html\":\"$out/sample-embedded.html\",\"expect\":\"$out/sample.json\",\"joints\":$(bvh_joints "$sample/dance.bvh")}")
    fi
  else
    echo "run.sh: the sample's report could not be made (segment/report not built yet?): $(head -c 300 "$out/sample.err")" >&2
  fi
else
  echo "run.sh: no generated sample in data/sample; testing the fixture page only" >&2
fi

# Perfume's 70 s take, when the shared data is there: size and frame rate on a real dance.
shared=${CHOREOSEG_SHARED_DATA:-$root/../shared/data}
aachan="$shared/perfume/aachan.bvh"
if [[ -n "$choreoseg" && -f "$aachan" ]]; then
  # No soundtrack ships with Perfume: the page plays on its own clock against a hand grid
  # (130 BPM: the periodicity its SOURCES.md measured in the motion).
  if "$choreoseg" segment "$aachan" --bpm 130 --first-beat 0 -o "$out/aachan.json" 2>"$out/aachan.err" &&
     "$choreoseg" report "$aachan" --bpm 130 --first-beat 0 -o "$out/aachan.html" 2>>"$out/aachan.err"; then
    pages+=("{\"name\":\"aachan\",\"html\":\"$out/aachan.html\",\"expect\":\"$out/aachan.json\",\"joints\":$(bvh_joints "$aachan"),\"silent\":true}")
  else
    echo "run.sh: aachan's report could not be made: $(head -c 300 "$out/aachan.err")" >&2
  fi
fi

(IFS=,; echo "[${pages[*]}]") > "$out/pages.json"
cd "$here"
CHOREOSEG_PAGES="$out/pages.json" CHOREOSEG_BROWSER_OUT="$out" CHOREOSEG_CHROMIUM="$chromium" \
  node --test --test-reporter=spec report.test.mjs
