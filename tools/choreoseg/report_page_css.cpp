// SPDX-License-Identifier: GPL-3.0-or-later
// The report page's style sheet (kept in a raw string so the page needs no file beside it).
#include "choreoseg/report_assets.h"

namespace choreoseg::report {

std::string report_page_css() {
    static const char* const text = R"css(
:root {
  --bg: #f6f7f9; --panel: #ffffff; --ink: #1d232b; --muted: #66707c; --line: #d9dde3;
  --stage: #161a20; --stage-ink: #e9edf2; --accent: #0072B2;
  font-family: system-ui, -apple-system, "Segoe UI", Roboto, "Helvetica Neue", Arial, sans-serif;
}
* { box-sizing: border-box; }
html, body { margin: 0; background: var(--bg); color: var(--ink); }
#app { max-width: 1600px; margin: 0 auto; padding: 12px 16px 24px; }
header.top { display: flex; flex-wrap: wrap; align-items: baseline; gap: 8px 18px; margin-bottom: 10px; }
header.top h1 { font-size: 19px; margin: 0; font-weight: 650; letter-spacing: .01em; }
header.top .meta { color: var(--muted); font-size: 13px; }
header.top .score { font-size: 13px; padding: 3px 9px; border-radius: 11px; background: #e8f4ec; color: #14532d; font-variant-numeric: tabular-nums; }
header.top .legend { margin-left: auto; display: flex; flex-wrap: wrap; gap: 4px 12px; font-size: 12px; color: var(--muted); }
.legend span.sw, .key span.sw { display: inline-block; width: 10px; height: 10px; border-radius: 2px; margin-right: 5px; vertical-align: -1px; }
.stage { display: grid; grid-template-columns: 1fr 1fr 230px; gap: 0; background: var(--stage); color: var(--stage-ink); border-radius: 10px; overflow: hidden; height: 340px; }
.view { position: relative; min-width: 0; border-right: 1px solid #262c35; }
.view canvas { display: block; width: 100%; height: 100%; }
.view .tag { position: absolute; left: 10px; top: 8px; font-size: 11px; letter-spacing: .08em; text-transform: uppercase; color: #8a94a3; }
.view .tag.key { top: auto; bottom: 8px; text-transform: none; letter-spacing: 0; }
.key span.sw { margin-left: 6px; }
.hud { display: flex; flex-direction: column; align-items: center; justify-content: center; gap: 6px; padding: 10px; text-align: center; }
.hud .count { font-size: 112px; line-height: 1; font-weight: 750; font-variant-numeric: tabular-nums; color: #fff; transition: transform .08s ease-out, color .08s; }
.hud .count.one { color: #5ab4ff; }
.hud .count.pulse { transform: scale(1.12); }
.hud .sub { font-size: 12px; color: #9aa4b2; letter-spacing: .04em; }
.hud .clock { font-size: 20px; font-variant-numeric: tabular-nums; color: #d8dee6; }
.hud .seg { font-size: 13px; color: #c9d1db; min-height: 2.6em; }
.controls { display: flex; flex-wrap: wrap; align-items: center; gap: 8px; margin: 10px 0 6px; }
.controls button { font: inherit; font-size: 13px; padding: 5px 11px; border: 1px solid var(--line); border-radius: 6px; background: var(--panel); color: var(--ink); cursor: pointer; }
.controls button:hover { border-color: #aab3bf; }
.controls button.primary { background: var(--accent); border-color: var(--accent); color: #fff; min-width: 76px; }
.controls label { font-size: 13px; color: var(--muted); display: flex; align-items: center; gap: 4px; }
.controls .status { font-size: 12px; color: var(--muted); margin-left: auto; }
.controls audio { height: 30px; }
.timeline { background: var(--panel); border: 1px solid var(--line); border-radius: 10px; padding: 4px 0 2px; user-select: none; }
.timeline svg { display: block; width: 100%; cursor: grab; }
.timeline svg.dragging { cursor: grabbing; }
.timeline .key { font-size: 11px; color: var(--muted); margin: 0 0 4px 118px; }
.timeline input[type=range] { width: calc(100% - 130px); margin: 2px 0 4px 118px; display: block; }
svg text { font-family: inherit; }
svg .lane-label { font-size: 11px; fill: var(--muted); }
svg .axis text { font-size: 10px; fill: var(--muted); font-variant-numeric: tabular-nums; }
svg .count-num { font-size: 10px; fill: #4a5562; text-anchor: middle; font-variant-numeric: tabular-nums; }
svg .count-num.one { font-weight: 700; fill: #0b4f80; }
svg .segment { cursor: pointer; }
svg .segment rect { stroke: #fff; stroke-width: 1; }
svg .segment:hover rect { filter: brightness(0.93); }
svg .segment.current rect { stroke: #1d232b; stroke-width: 1.5; }
svg .segment text { font-size: 11px; fill: #25303b; pointer-events: none; }
footer { margin-top: 8px; font-size: 12px; color: var(--muted); }
kbd { font-family: inherit; font-size: 11px; border: 1px solid var(--line); border-bottom-width: 2px; border-radius: 3px; padding: 0 4px; background: #fff; }
)css";
    return text;
}

}  // namespace choreoseg::report
