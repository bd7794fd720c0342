// SPDX-License-Identifier: GPL-3.0-or-later
// The report page's script: decodes the data block, draws the timeline and the figure, plays.
#include "choreoseg/report_assets.h"

namespace choreoseg::report {

std::string report_page_js() {
    static const char* const text = R"js(
(function () {
'use strict';
// choreoseg report page. Everything shown comes from the data block written by the C++ side;
// this script only decodes, draws and plays.
const D = JSON.parse(document.getElementById('report-data').textContent);
if (D.version !== 1) throw new Error('choreoseg report: data version ' + D.version + ' is not supported');

// ---------- decoding ----------
function bytesOf(b64) {
  const bin = atob(b64);
  const u = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) u[i] = bin.charCodeAt(i);
  return u;
}
function decodeSeries(s) {
  if (!s) return null;
  const dv = new DataView(bytesOf(s.u16).buffer);
  const v = new Float32Array(s.count);
  for (let i = 0; i < s.count; i++) v[i] = s.lo + (s.hi - s.lo) * dv.getUint16(2 * i, true) / 65535;
  return { start: s.start_s, step: s.step_s, lo: s.lo, hi: s.hi, v: v };
}
function decodeSkeleton(sk) {
  const dv = new DataView(bytesOf(sk.i16).buffer);
  const n = dv.byteLength / 2;
  const p = new Float32Array(n);
  for (let i = 0; i < n; i++) p[i] = sk.origin + sk.scale * dv.getInt16(2 * i, true);
  return p;
}
const env = decodeSeries(D.envelope);
const nov = decodeSeries(D.novelty);
const theta = decodeSeries(D.theta_dif);
const SK = D.skeleton;
const J = SK.joints.length;
const P = decodeSkeleton(SK);
const frames = SK.frames;
const duration = Math.max(D.duration_s, 0.001);

// ---------- helpers ----------
function h(tag, attrs, kids) {
  const e = document.createElement(tag);
  for (const k in attrs || {}) {
    if (k === 'text') e.textContent = attrs[k];
    else if (k === 'html') e.innerHTML = attrs[k];
    else e.setAttribute(k, attrs[k]);
  }
  for (const c of kids || []) e.appendChild(c);
  return e;
}
function esc(s) {
  return String(s).replace(/[&<>"']/g, c => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' }[c]));
}
function fmtTime(t) {
  const s = Math.max(0, t);
  const m = Math.floor(s / 60);
  return m + ':' + (s - 60 * m).toFixed(2).padStart(5, '0');
}
// Index of the last element of a sorted array <= x (-1 when none).
function lastAtOrBefore(arr, x) {
  let lo = 0, hi = arr.length - 1, ans = -1;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    if (arr[mid] <= x) { ans = mid; lo = mid + 1; } else hi = mid - 1;
  }
  return ans;
}
function sourceStyle(name) {
  return D.sources[name] || { label: name, colour: '#777777' };
}
const C = D.colours;

// ---------- page skeleton ----------
const app = document.getElementById('app');
const scoreText = D.truth
  ? 'P ' + D.truth.precision.toFixed(2) + ' · R ' + D.truth.recall.toFixed(2) + ' · F1 ' + D.truth.f1.toFixed(2) +
    ' (' + D.truth.tolerance_label + ')'
  : '';
const usedSources = new Set();
for (const b of D.boundaries) for (const s of b.sources) usedSources.add(s);
const legend = h('div', { class: 'legend' });
for (const name of Object.keys(D.sources).concat([...usedSources].filter(s => !(s in D.sources)))) {
  if (!usedSources.has(name)) continue;
  const st = sourceStyle(name);
  legend.appendChild(h('span', { html: '<span class="sw" style="background:' + esc(st.colour) + '"></span>' + esc(st.label) }));
}
const header = h('header', { class: 'top' }, [
  h('h1', { text: D.title || 'choreoseg report' }),
  h('span', { class: 'meta', text: [D.method && 'method ' + D.method, D.bpm && D.bpm.toFixed(1) + ' BPM',
    D.meter + '/4', D.boundaries.length + ' boundaries', D.segments.length + ' segments',
    'offset ' + D.offset_s.toFixed(3) + ' s'].filter(Boolean).join(' · ') }),
]);
if (scoreText) header.appendChild(h('span', { class: 'score', id: 'score', text: scoreText }));
header.appendChild(legend);

// Bones of the dancer's left side blue, right side orange, as in the foot lanes below.
const boneColour = { L: '#5ab4ff', R: '#ff9b54', C: '#e9edf2' };
const figureKey = () => h('span', { class: 'tag key', html: '<span class="sw" style="background:' + boneColour.L +
  '"></span>left <span class="sw" style="background:' + boneColour.R + '"></span>right' });
const front = h('canvas', { id: 'front' });
const side = h('canvas', { id: 'side' });
// Before the first beat there is no count: a blank of the digits' height, and a word below.
const kNoCount = '\u00a0';
const countEl = h('div', { class: 'count', id: 'count', text: kNoCount });
const phraseEl = h('div', { class: 'sub', id: 'phrase', text: '' });
const clockEl = h('div', { class: 'clock', id: 'clock', text: fmtTime(0) });
const segEl = h('div', { class: 'seg', id: 'seginfo', text: '' });
const stage = h('section', { class: 'stage' }, [
  h('div', { class: 'view' }, [front, h('span', { class: 'tag', text: 'front' }), figureKey()]),
  h('div', { class: 'view' }, [side, h('span', { class: 'tag', text: 'side' }), figureKey()]),
  h('div', { class: 'hud' }, [h('div', { class: 'sub', text: 'count' }), countEl, phraseEl, clockEl, segEl]),
]);

const audio = h('audio', { id: 'audio', preload: 'auto', controls: '' });
const playBtn = h('button', { class: 'primary', id: 'play', text: 'Play' });
const zoomIn = h('button', { id: 'zoom-in', text: 'Zoom +', title: 'zoom in (+)' });
const zoomOut = h('button', { id: 'zoom-out', text: 'Zoom −', title: 'zoom out (−)' });
const zoomFit = h('button', { id: 'zoom-fit', text: 'Fit', title: 'whole take (0)' });
const followBox = h('input', { type: 'checkbox', id: 'follow', checked: '' });
const statusEl = h('span', { class: 'status', id: 'status', text: '' });
const controls = h('section', { class: 'controls' }, [playBtn, zoomOut, zoomIn, zoomFit,
  h('label', {}, [followBox, document.createTextNode('follow playhead')]), audio, statusEl]);

const svg = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
svg.setAttribute('id', 'timeline');
const scroll = h('input', { type: 'range', id: 'scroll', min: '0', max: '1000', value: '0' });
const timelineKey = h('div', { class: 'key', id: 'timeline-key', html:
  '<span class="sw" style="background:' + esc(C.symmetric) + '"></span>arms symmetric (elbow Δθ below the threshold) · ' +
  '<span class="sw" style="background:' + esc(C.left) + '"></span>left / ' +
  '<span class="sw" style="background:' + esc(C.right) + '"></span>right foot on the floor, ▼ where it lands' });
const timeline = h('section', { class: 'timeline' }, [svg, scroll, timelineKey]);
const footer = h('footer', { html: 'Click a segment to play it · click elsewhere to seek · wheel to zoom, drag or shift+wheel to scroll · ' +
  '<kbd>Space</kbd> play/pause · <kbd>+</kbd>/<kbd>−</kbd> zoom · <kbd>0</kbd> fit · <kbd>←</kbd>/<kbd>→</kbd> one beat' });
app.append(header, stage, controls, timeline, footer);

// ---------- clock: the <audio> element when it plays, else the page's own ----------
let audioUsable = !!D.audio;
let internal = { playing: false, t0: 0, wall0: 0 };
let stopAt = null;
if (D.audio) audio.src = D.audio; else { audio.style.display = 'none'; statusEl.textContent = 'no soundtrack: silent playback'; }
audio.addEventListener('error', () => {
  if (!D.audio) return;
  audioUsable = false;
  statusEl.textContent = 'soundtrack not found (' + D.audio + '): silent playback';
});
function now() {
  if (audioUsable) return audio.currentTime;
  return internal.playing ? Math.min(duration, internal.t0 + (performance.now() - internal.wall0) / 1000) : internal.t0;
}
function playing() { return audioUsable ? !audio.paused : internal.playing; }
function seek(t) {
  t = Math.max(0, Math.min(duration, t));
  internal.t0 = t; internal.wall0 = performance.now();
  if (audioUsable) audio.currentTime = t;
  dirty = true;
}
function play() {
  if (audioUsable) {
    audio.play().catch(() => { audioUsable = false; internal.t0 = audio.currentTime; play(); });
  } else {
    internal.t0 = now(); internal.wall0 = performance.now(); internal.playing = true;
  }
  playBtn.textContent = 'Pause';
}
function pause() {
  if (audioUsable) audio.pause();
  internal.t0 = now(); internal.playing = false;
  playBtn.textContent = 'Play';
  dirty = true;
}
audio.addEventListener('pause', () => { playBtn.textContent = 'Play'; });
audio.addEventListener('play', () => { playBtn.textContent = 'Pause'; });
function playSegment(i) {
  const s = D.segments[i];
  stopAt = s.end_s;
  seek(s.start_s);
  play();
}
playBtn.addEventListener('click', () => { stopAt = null; playing() ? pause() : play(); });

// ---------- timeline ----------
const GUTTER = 112, RIGHT = 12;
const lanes = [];
let laneY = 0;
function lane(id, label, height) { lanes.push({ id, label, y: laneY, h: height }); laneY += height; }
lane('axis', '', 20);
lane('segments', 'segments', 30);
lane('beats', 'beats · counts', 34);
if (env || nov) lane('audio', 'audio · onsets', 54);
if (theta) lane('arms', 'elbow Δθ (°)', 54);
for (const f of D.feet) lane('foot-' + f.foot, f.foot + ' foot', 18);
if (D.truth) lane('truth', 'truth', 28);
lane('pad', '', 6);
const laneOf = {};
for (const l of lanes) laneOf[l.id] = l;
const H = laneY;
svg.setAttribute('height', H);

// The timeline opens on the take (audio time of its first to its last frame), not the song.
const takeSpan = SK.frames > 0
  ? [Math.max(0, D.offset_s), Math.min(duration, D.offset_s + (SK.frames - 1) / SK.fps)]
  : [0, duration];
if (!(takeSpan[1] > takeSpan[0])) takeSpan.splice(0, 2, 0, duration);
let view = { t0: 0, t1: duration };
let W = 800;
function plotW() { return Math.max(50, W - GUTTER - RIGHT); }
function X(t) { return GUTTER + (t - view.t0) / (view.t1 - view.t0) * plotW(); }
function T(x) { return view.t0 + (x - GUTTER) / plotW() * (view.t1 - view.t0); }
function f1(x) { return Math.round(x * 10) / 10; }
function setView(t0, t1) {
  const minSpan = 1.0;
  let span = Math.max(minSpan, Math.min(duration, t1 - t0));
  t0 = Math.max(0, Math.min(duration - span, t0));
  view = { t0: t0, t1: t0 + span };
  scroll.disabled = span >= duration;
  scroll.value = String(span >= duration ? 0 : Math.round(1000 * t0 / (duration - span)));
  renderTimeline();
}
function zoomBy(factor, centre) {
  const c = centre === undefined ? (view.t0 + view.t1) / 2 : centre;
  const a = (c - view.t0) / (view.t1 - view.t0);
  const span = (view.t1 - view.t0) * factor;
  setView(c - a * span, c - a * span + span);
}

// Curve through a series inside the view: raw points when sparse, else min and max per pixel.
function curvePoints(s, y0, hgt, lo, hi) {
  if (!s) return '';
  const n = s.v.length;
  const yOf = v => f1(y0 + hgt - (Math.min(hi, Math.max(lo, v)) - lo) / (hi - lo || 1) * hgt);
  const i0 = Math.max(0, Math.floor((view.t0 - s.start) / s.step) - 1);
  const i1 = Math.min(n - 1, Math.ceil((view.t1 - s.start) / s.step) + 1);
  if (i1 < i0) return '';
  const pts = [];
  const pw = plotW();
  if (i1 - i0 <= 2 * pw) {
    for (let i = i0; i <= i1; i++) pts.push(f1(X(s.start + i * s.step)) + ',' + yOf(s.v[i]));
  } else {
    let i = i0;
    for (let px = 0; px < pw && i <= i1; px++) {
      const tEnd = T(GUTTER + px + 1);
      let mn = Infinity, mx = -Infinity;
      while (i <= i1 && s.start + i * s.step < tEnd) { mn = Math.min(mn, s.v[i]); mx = Math.max(mx, s.v[i]); i++; }
      if (mn === Infinity) continue;
      const x = GUTTER + px + 0.5;
      pts.push(x + ',' + yOf(mx), x + ',' + yOf(mn));
    }
  }
  return pts.join(' ');
}
function envelopePath(s, l) {
  if (!s) return '';
  const mid = l.y + l.h / 2, half = l.h / 2 - 3;
  const pw = plotW();
  const top = [], bot = [];
  let i = Math.max(0, Math.floor((view.t0 - s.start) / s.step));
  for (let px = 0; px <= pw; px++) {
    const tEnd = T(GUTTER + px + 1);
    let mx = 0, any = false;
    while (i < s.v.length && s.start + i * s.step < tEnd) { mx = Math.max(mx, s.v[i]); i++; any = true; }
    if (!any && i < s.v.length && i > 0) mx = s.v[i - 1];
    const a = (mx - 0) / (s.hi > 0 ? s.hi : 1) * half;
    top.push((GUTTER + px) + ',' + f1(mid - a));
    bot.push((GUTTER + px) + ',' + f1(mid + a));
  }
  return 'M' + top.join(' L') + ' L' + bot.reverse().join(' L') + 'Z';
}
function niceStep(span, px) {
  const target = span / Math.max(1, px / 90);
  const steps = [0.1, 0.2, 0.5, 1, 2, 5, 10, 15, 30, 60, 120, 300];
  for (const s of steps) if (s >= target) return s;
  return 600;
}
function inView(t, pad) { return t >= view.t0 - (pad || 0) && t <= view.t1 + (pad || 0); }

let currentSeg = -1;
function renderTimeline() {
  W = svg.clientWidth || svg.parentNode.clientWidth || 800;
  svg.setAttribute('viewBox', '0 0 ' + W + ' ' + H);
  const o = [];
  o.push('<defs><clipPath id="plot-clip"><rect x="' + GUTTER + '" y="0" width="' + plotW() + '" height="' + H + '"/></clipPath></defs>');
  // lane backgrounds and labels
  lanes.forEach((l, k) => {
    if (l.id === 'axis' || l.id === 'pad') return;
    o.push('<rect x="' + GUTTER + '" y="' + l.y + '" width="' + plotW() + '" height="' + l.h + '" fill="' + (k % 2 ? '#fbfbfc' : '#f4f6f8') + '"/>');
    o.push('<text class="lane-label" x="8" y="' + (l.y + l.h / 2 + 4) + '">' + esc(l.label) + '</text>');
  });
  o.push('<g clip-path="url(#plot-clip)">');
  // axis
  const ax = laneOf.axis;
  const step = niceStep(view.t1 - view.t0, plotW());
  o.push('<g class="axis">');
  for (let t = Math.ceil(view.t0 / step) * step; t <= view.t1 + 1e-9; t += step) {
    const x = f1(X(t));
    o.push('<line x1="' + x + '" x2="' + x + '" y1="' + (ax.y + 14) + '" y2="' + (ax.y + 20) + '" stroke="#9aa3ad"/>');
    o.push('<text x="' + (x + 3) + '" y="' + (ax.y + 12) + '">' + (step < 1 ? t.toFixed(1) : fmtTime(t).replace(/\.00$/, '')) + '</text>');
  }
  o.push('</g>');
  // symmetric runs, shaded across the arms lane
  const arms = laneOf.arms;
  if (arms) {
    for (const r of D.symmetric_runs) {
      if (r[1] < view.t0 || r[0] > view.t1) continue;
      o.push('<rect class="symmetric-run" x="' + f1(X(r[0])) + '" y="' + arms.y + '" width="' + f1(Math.max(1, X(r[1]) - X(r[0]))) + '" height="' + arms.h + '" fill="' + C.symmetric + '"/>');
    }
  }
  // segments
  const sl = laneOf.segments;
  D.segments.forEach((s, i) => {
    if (s.end_s < view.t0 || s.start_s > view.t1) return;
    const x0 = X(s.start_s), x1 = X(s.end_s);
    const fill = i % 2 ? '#dbe7f3' : '#c7daee';
    o.push('<g class="segment' + (i === currentSeg ? ' current' : '') + '" data-seg="' + i + '" data-start="' + s.start_s + '">' +
      '<title>segment ' + (i + 1) + ': ' + s.start_s.toFixed(2) + '–' + s.end_s.toFixed(2) + ' s, ' + s.beats + ' beats' + (s.label ? ' · ' + esc(s.label) : '') + ' (click to play)</title>' +
      '<rect x="' + f1(x0) + '" y="' + (sl.y + 3) + '" width="' + f1(Math.max(1, x1 - x0)) + '" height="' + (sl.h - 6) + '" rx="3" fill="' + fill + '"/>' +
      (x1 - x0 > 26 ? '<text x="' + f1(x0 + 5) + '" y="' + (sl.y + sl.h / 2 + 4) + '">' + (i + 1) + (x1 - x0 > 70 ? ' · ' + s.beats + ' b' : '') + '</text>' : '') +
      '</g>');
  });
  // audio lane: envelope + novelty
  const al = laneOf.audio;
  if (al && env) o.push('<path class="envelope" d="' + envelopePath(env, al) + '" fill="' + C.envelope + '" opacity="0.55"/>');
  if (al && nov) o.push('<polyline class="novelty" points="' + curvePoints(nov, al.y + 3, al.h - 6, nov.lo, nov.hi) + '" fill="none" stroke="' + C.novelty + '" stroke-width="1"/>');
  // arms lane: theta_dif + threshold
  if (arms && theta) {
    const hi = Math.max(theta.hi, D.symmetry_threshold_deg * 2, 1);
    o.push('<polyline class="theta" points="' + curvePoints(theta, arms.y + 3, arms.h - 6, 0, hi) + '" fill="none" stroke="' + C.theta + '" stroke-width="1.2"/>');
    const ty = f1(arms.y + 3 + (arms.h - 6) * (1 - D.symmetry_threshold_deg / hi));
    o.push('<line class="threshold" x1="' + GUTTER + '" x2="' + (GUTTER + plotW()) + '" y1="' + ty + '" y2="' + ty + '" stroke="' + C.theta + '" stroke-dasharray="4 3" opacity="0.8"/>');
    o.push('<text x="' + (GUTTER + plotW() - 4) + '" y="' + (ty - 3) + '" font-size="10" fill="' + C.theta + '" text-anchor="end">threshold ' + D.symmetry_threshold_deg.toFixed(0) + '°</text>');
  }
  // feet
  for (const f of D.feet) {
    const l = laneOf['foot-' + f.foot];
    const col = f.foot === 'left' ? C.left : C.right;
    for (const c of f.contacts) {
      if (c[1] < view.t0 || c[0] > view.t1) continue;
      o.push('<rect class="contact" x="' + f1(X(c[0])) + '" y="' + (l.y + 4) + '" width="' + f1(Math.max(1, X(c[1]) - X(c[0]))) + '" height="' + (l.h - 8) + '" fill="' + col + '" opacity="0.45" rx="2"/>');
    }
    for (const t of f.touchdowns) {
      if (!inView(t, 1)) continue;
      const x = f1(X(t));
      o.push('<path class="touchdown" d="M' + (x - 4) + ',' + (l.y + 2) + ' L' + (x + 4) + ',' + (l.y + 2) + ' L' + x + ',' + (l.y + l.h - 3) + 'Z" fill="' + col + '"/>');
    }
  }
  // beats: ticks, downbeats, 8-count starts, counts 1-8
  const bl = laneOf.beats;
  const beatPx = D.beats.length > 1 ? plotW() * (D.beats[D.beats.length - 1] - D.beats[0]) / (D.beats.length - 1) / (view.t1 - view.t0) : 0;
  const downs = new Set(D.downbeats), eights = new Set(D.eight_counts);
  let phrase = 0;
  D.beats.forEach((b, i) => {
    if (eights.has(i) && b >= -1e-6) phrase++;
    if (!inView(b, 0.5)) return;
    const x = f1(X(b));
    if (eights.has(i)) {
      o.push('<line class="eight-count" x1="' + x + '" x2="' + x + '" y1="' + bl.y + '" y2="' + (bl.y + bl.h) + '" stroke="#0b4f80" stroke-width="2"/>');
      if (beatPx * 8 > 40) o.push('<text x="' + (x + 3) + '" y="' + (bl.y + 10) + '" font-size="9" fill="#0b4f80">8c ' + phrase + '</text>');
    } else {
      const dn = downs.has(i);
      o.push('<line class="' + (dn ? 'downbeat' : 'beat') + '" x1="' + x + '" x2="' + x + '" y1="' + (bl.y + (dn ? 8 : 16)) + '" y2="' + (bl.y + bl.h - 12) + '" stroke="' + (dn ? '#4a5562' : '#9aa3ad') + '"/>');
    }
    if (beatPx >= 13) {
      const c = D.counts[i];
      o.push('<text class="count-num' + (c === 1 ? ' one' : '') + '" x="' + x + '" y="' + (bl.y + bl.h - 2) + '">' + c + '</text>');
    }
  });
  // truth lane
  if (D.truth) {
    const tl = laneOf.truth;
    const tr = D.truth;
    tr.times.forEach((t, i) => {
      const tol = tr.tolerance_s[i] || 0;
      if (!inView(t, tol + 1)) return;
      const x = f1(X(t));
      const col = tr.matched[i] ? C.match : C.miss;
      if (tol > 0) o.push('<rect x="' + f1(X(t - tol)) + '" y="' + (tl.y + 3) + '" width="' + f1(Math.max(1, X(t + tol) - X(t - tol))) + '" height="' + (tl.h - 6) + '" fill="' + col + '" opacity="0.12"/>');
      o.push('<path class="truth-mark ' + (tr.matched[i] ? 'match' : 'miss') + '" d="M' + x + ',' + (tl.y + 5) + ' l5,' + (tl.h / 2 - 5) + ' l-5,' + (tl.h / 2 - 5) + ' l-5,' + (-(tl.h / 2 - 5)) + 'Z" fill="' + col + '"><title>truth ' + t.toFixed(2) + ' s: ' + (tr.matched[i] ? 'matched' : 'missed') + '</title></path>');
    });
    D.boundaries.forEach((b, i) => {
      if (tr.predicted_matched[i] || !inView(b.t, 1)) return;
      const x = f1(X(b.t)), y = tl.y + tl.h / 2;
      o.push('<path class="false-positive" d="M' + (x - 4) + ',' + (y - 4) + ' L' + (x + 4) + ',' + (y + 4) + ' M' + (x - 4) + ',' + (y + 4) + ' L' + (x + 4) + ',' + (y - 4) + '" stroke="' + C.miss + '" stroke-width="2"><title>predicted boundary ' + b.t.toFixed(2) + ' s: no truth within tolerance</title></path>');
    });
  }
  // boundaries: a line over every lane below the axis, a cap with one dot per source
  const by0 = laneOf.segments.y, by1 = H - 6;
  D.boundaries.forEach((b, i) => {
    const x = f1(X(b.t));
    const first = sourceStyle(b.sources[0] || '');
    let g = '<g class="boundary" data-i="' + i + '" data-t="' + b.t + '" data-sources="' + esc(b.sources.join(' ')) + '">' +
      '<title>boundary ' + b.t.toFixed(3) + ' s · frame ' + b.frame + (b.beat !== null ? ' · beat ' + b.beat : ' · off the grid') + ' · ' + esc(b.sources.map(s => sourceStyle(s).label).join(' + ')) + '</title>' +
      '<line x1="' + x + '" x2="' + x + '" y1="' + by0 + '" y2="' + by1 + '" stroke="' + first.colour + '" stroke-width="1.6" opacity="0.85"/>';
    b.sources.forEach((s, k) => {
      g += '<circle cx="' + x + '" cy="' + (by0 + 4 + 7 * k) + '" r="3.2" fill="' + sourceStyle(s).colour + '" stroke="#fff" stroke-width="0.8"/>';
    });
    o.push(g + '</g>');
  });
  o.push('<line id="playhead" x1="0" x2="0" y1="0" y2="' + H + '" stroke="#d7263d" stroke-width="1.5"/>');
  o.push('</g>');
  svg.innerHTML = o.join('');
  playhead = svg.querySelector('#playhead');
  placePlayhead(now());
}
let playhead = null;
function placePlayhead(t) {
  if (!playhead) return;
  const x = f1(X(t));
  playhead.setAttribute('x1', x);
  playhead.setAttribute('x2', x);
  playhead.style.display = inView(t) ? '' : 'none';
}

// interaction: click a segment to play it, elsewhere to seek; drag or wheel to move and zoom
let drag = null;
svg.addEventListener('pointerdown', e => {
  drag = { x: e.clientX, t0: view.t0, t1: view.t1, moved: false };
  svg.setPointerCapture(e.pointerId);
});
svg.addEventListener('pointermove', e => {
  if (!drag) return;
  const dx = e.clientX - drag.x;
  if (Math.abs(dx) > 3) { drag.moved = true; svg.classList.add('dragging'); }
  if (drag.moved) {
    const dt = -dx / plotW() * (drag.t1 - drag.t0);
    setView(drag.t0 + dt, drag.t1 + dt);
  }
});
svg.addEventListener('pointerup', e => {
  const d = drag;
  drag = null;
  svg.classList.remove('dragging');
  if (!d || d.moved) return;
  const target = document.elementFromPoint(e.clientX, e.clientY);
  const seg = target && target.closest ? target.closest('.segment') : null;
  if (seg) { playSegment(Number(seg.getAttribute('data-seg'))); return; }
  const r = svg.getBoundingClientRect();
  const x = (e.clientX - r.left) * W / r.width;
  if (x >= GUTTER) { stopAt = null; seek(T(x)); }
});
svg.addEventListener('wheel', e => {
  e.preventDefault();
  const r = svg.getBoundingClientRect();
  const x = (e.clientX - r.left) * W / r.width;
  if (e.shiftKey || Math.abs(e.deltaX) > Math.abs(e.deltaY)) {
    const d = (e.shiftKey ? e.deltaY : e.deltaX) / plotW() * (view.t1 - view.t0);
    setView(view.t0 + d, view.t1 + d);
  } else {
    zoomBy(Math.exp(e.deltaY * 0.0015), T(Math.max(GUTTER, x)));
  }
}, { passive: false });
scroll.addEventListener('input', () => {
  const span = view.t1 - view.t0;
  const t0 = Number(scroll.value) / 1000 * (duration - span);
  setView(t0, t0 + span);
});
zoomIn.addEventListener('click', () => zoomBy(0.5, playing() ? now() : undefined));
zoomOut.addEventListener('click', () => zoomBy(2));
zoomFit.addEventListener('click', () => setView(takeSpan[0], takeSpan[1]));
function beatStep(dir) {
  const t = now();
  const i = lastAtOrBefore(D.beats, t + (dir > 0 ? 1e-3 : -1e-3));
  const j = dir > 0 ? i + 1 : (D.beats[i] < t - 1e-3 ? i : i - 1);
  if (j >= 0 && j < D.beats.length) seek(D.beats[j]);
}
document.addEventListener('keydown', e => {
  if (e.target && (e.target.tagName === 'INPUT' || e.target.tagName === 'AUDIO') && e.key !== ' ') return;
  if (e.key === ' ') { e.preventDefault(); stopAt = null; playing() ? pause() : play(); }
  else if (e.key === '+' || e.key === '=') zoomBy(0.5, now());
  else if (e.key === '-' || e.key === '_') zoomBy(2, now());
  else if (e.key === '0') setView(takeSpan[0], takeSpan[1]);
  else if (e.key === 'ArrowRight') { e.preventDefault(); beatStep(1); }
  else if (e.key === 'ArrowLeft') { e.preventDefault(); beatStep(-1); }
});

// ---------- the figure ----------
// 'L', 'R' or 'C' per joint, from the body map the analysis used (report_joint_sides.h).
const sideOf = SK.joints.map((n, j) => (SK.sides || '')[j] || 'C');
const yMin = SK.min[1], yMax = SK.max[1];
const figH = Math.max(1e-6, yMax - yMin);
const stats = { rafIntervals: [], drawn: 0, jointsDrawn: { front: 0, side: 0 }, lastRaf: 0 };

function sizeCanvas(c) {
  const dpr = window.devicePixelRatio || 1;
  const r = c.getBoundingClientRect();
  const w = Math.max(1, Math.round(r.width * dpr)), hh = Math.max(1, Math.round(r.height * dpr));
  if (c.width !== w || c.height !== hh) { c.width = w; c.height = hh; }
  return dpr;
}
// Position of joint j at fractional frame f (linear between the two nearest frames).
const pos = new Float32Array(3 * J);
function posesAt(f) {
  const a = Math.max(0, Math.min(frames - 1, Math.floor(f)));
  const b = Math.min(frames - 1, a + 1);
  const w = Math.max(0, Math.min(1, f - a));
  const ia = a * J * 3, ib = b * J * 3;
  for (let k = 0; k < 3 * J; k++) pos[k] = P[ia + k] * (1 - w) + P[ib + k] * w;
}
// The root's horizontal position, which the camera follows.
function rootIndex() { const r = SK.parents.indexOf(-1); return r >= 0 ? r : 0; }
const ROOT = rootIndex();
// Screen x of a joint in each view: its position along the view's horizontal axis (the C++
// side reads the dancer's mean facing; older data without one gets the BVH convention).
const VIEW = SK.view || { front: [1, 0, 0], side: [0, 0, -1] };
function drawView(c, axisVec, name) {
  const along = j => pos[3 * j] * axisVec[0] + pos[3 * j + 2] * axisVec[2];
  const dpr = sizeCanvas(c);
  const ctx = c.getContext('2d');
  const w = c.width, hh = c.height;
  ctx.clearRect(0, 0, w, hh);
  if (!frames || !J) {
    ctx.fillStyle = '#8a94a3'; ctx.font = (13 * dpr) + 'px system-ui'; ctx.fillText('no skeleton', 16 * dpr, 40 * dpr);
    stats.jointsDrawn[name] = 0;
    return;
  }
  const s = hh * 0.78 / figH;
  const floorY = hh * 0.9;
  const cx = along(ROOT);
  const px = v => w / 2 + (v - cx) * s;
  const py = v => floorY - (v - yMin) * s;
  // floor with marks that slide as the dancer travels
  ctx.strokeStyle = '#39414d'; ctx.lineWidth = dpr;
  ctx.beginPath(); ctx.moveTo(0, floorY); ctx.lineTo(w, floorY); ctx.stroke();
  const gap = figH / 2;
  ctx.strokeStyle = '#2b323c';
  for (let g = Math.floor((cx - w / s) / gap) * gap; g < cx + w / s; g += gap) {
    const x = px(g);
    ctx.beginPath(); ctx.moveTo(x, floorY); ctx.lineTo(x - 12 * dpr, floorY + 10 * dpr); ctx.stroke();
  }
  // shadow under the figure
  ctx.fillStyle = 'rgba(0,0,0,0.35)';
  ctx.beginPath(); ctx.ellipse(w / 2, floorY, figH * s * 0.18, 5 * dpr, 0, 0, 2 * Math.PI); ctx.fill();
  ctx.lineCap = 'round';
  ctx.lineWidth = 3.2 * dpr;
  for (let j = 0; j < J; j++) {
    const p = SK.parents[j];
    if (p === undefined || p < 0) continue;
    ctx.strokeStyle = boneColour[sideOf[j]];
    ctx.beginPath();
    ctx.moveTo(px(along(p)), py(pos[3 * p + 1]));
    ctx.lineTo(px(along(j)), py(pos[3 * j + 1]));
    ctx.stroke();
  }
  let n = 0;
  for (let j = 0; j < J; j++) {
    ctx.fillStyle = j === ROOT ? '#ffffff' : boneColour[sideOf[j]];
    ctx.beginPath(); ctx.arc(px(along(j)), py(pos[3 * j + 1]), (j === ROOT ? 4.5 : 3) * dpr, 0, 2 * Math.PI); ctx.fill();
    n++;
  }
  stats.jointsDrawn[name] = n;
}

// ---------- HUD ----------
let lastCountBeat = -2;
// Beats and 8-counts are numbered from the audio clock's zero (a hand grid extends before it).
const firstBeat = Math.max(0, lastAtOrBefore(D.beats, -1e-6) + 1);
const firstPhrase = D.eight_counts.filter(i => D.beats[i] < -1e-6).length;
function updateHud(t) {
  clockEl.textContent = fmtTime(t) + ' / ' + fmtTime(duration);
  const i = lastAtOrBefore(D.beats, t + 0.005);
  if (i !== lastCountBeat) {
    lastCountBeat = i;
    if (i < 0) { countEl.textContent = kNoCount; countEl.className = 'count'; phraseEl.textContent = D.beats.length ? 'before the first beat' : 'no beats'; }
    else {
      const c = D.counts[i];
      countEl.textContent = String(c);
      countEl.className = 'count pulse' + (c === 1 ? ' one' : '');
      setTimeout(() => countEl.classList.remove('pulse'), 90);
      const ph = lastAtOrBefore(D.eight_counts, i) - firstPhrase;
      phraseEl.textContent = 'beat ' + (i + 1 - firstBeat) + (ph >= 0 ? ' · 8-count ' + (ph + 1) : '');
    }
  }
  let si = -1;
  for (let k = 0; k < D.segments.length; k++) if (D.segments[k].start_s <= t + 1e-6) si = k;
  if (si >= 0 && t > D.segments[si].end_s + 1e-6) si = -1;
  if (si !== currentSeg) {
    currentSeg = si;
    for (const g of svg.querySelectorAll('.segment')) g.classList.toggle('current', Number(g.getAttribute('data-seg')) === si);
    if (si < 0) segEl.textContent = '';
    else {
      const s = D.segments[si];
      const b = D.boundaries.find(x => Math.abs(x.t - s.start_s) < 1e-3);
      segEl.textContent = 'segment ' + (si + 1) + ' of ' + D.segments.length + ' · ' + s.beats + ' beats' +
        (b ? ' · starts on ' + b.sources.map(x => sourceStyle(x).label).join(' + ') : '');
    }
  }
}

// ---------- the loop ----------
let dirty = true;
let lastT = -1;
function tick(ts) {
  if (stats.lastRaf) {
    stats.rafIntervals.push(ts - stats.lastRaf);
    if (stats.rafIntervals.length > 5000) stats.rafIntervals.shift();
  }
  stats.lastRaf = ts;
  let t = now();
  if (stopAt !== null && t >= stopAt) { pause(); seek(stopAt); stopAt = null; t = now(); }
  if (!audioUsable && internal.playing && t >= duration) pause();
  if (t !== lastT || dirty) {
    lastT = t; dirty = false;
    posesAt((t - D.offset_s) * SK.fps);
    drawView(front, VIEW.front, 'front');
    drawView(side, VIEW.side, 'side');
    stats.drawn++;
    updateHud(t);
    if (followBox.checked && playing() && (t > view.t1 - 0.02 * (view.t1 - view.t0) || t < view.t0)) {
      const span = view.t1 - view.t0;
      setView(t - 0.1 * span, t + 0.9 * span);
    } else placePlayhead(t);
  }
  requestAnimationFrame(tick);
}
new ResizeObserver(() => { renderTimeline(); dirty = true; }).observe(timeline);
window.addEventListener('resize', () => { dirty = true; });
setView(takeSpan[0], takeSpan[1]);
requestAnimationFrame(tick);

// For tests and the curious: the decoded data, the clock and drawing statistics.
window.choreoseg = { data: D, stats: stats, seek: seek, play: play, pause: pause, playSegment: playSegment,
  now: now, setView: setView, takeSpan: takeSpan.slice(), viewAxes: VIEW, get view() { return view; }, get audioUsable() { return audioUsable; } };
})();
)js";
    return text;
}

}  // namespace choreoseg::report
