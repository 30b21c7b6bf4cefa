// Small SVG charts for the narrowgap reports, drawn without any library.
// NG.chart(element, options) draws line, bar and point series on shared axes;
// it returns a handle whose setCursor(x) moves a vertical cursor line.
(function () {
  'use strict';
  const SVG = 'http://www.w3.org/2000/svg';  // the SVG namespace name, not a download

  function el(name, attrs, parent) {
    const e = document.createElementNS(SVG, name);
    for (const k in attrs) e.setAttribute(k, attrs[k]);
    if (parent) parent.appendChild(e);
    return e;
  }

  function text(parent, x, y, s, attrs) {
    const t = el('text', Object.assign({ x: x, y: y }, attrs || {}), parent);
    t.textContent = s;
    return t;
  }

  // About n round tick values covering [lo, hi].
  function ticks(lo, hi, n) {
    if (!(hi > lo)) { hi = lo + 1; }
    const raw = (hi - lo) / Math.max(1, n);
    const mag = Math.pow(10, Math.floor(Math.log10(raw)));
    const step = [1, 2, 2.5, 5, 10].map(function (m) { return m * mag; }).find(function (s) { return s >= raw; });
    const out = [];
    for (let v = Math.ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step) out.push(Math.abs(v) < 1e-12 ? 0 : v);
    return out;
  }

  function fmt(v) {
    const a = Math.abs(v);
    if (a >= 1000) return v.toFixed(0);
    if (a >= 10 || v === 0) return String(Math.round(v * 10) / 10);
    return String(Math.round(v * 100) / 100);
  }

  function extent(values, pad) {
    let lo = Infinity, hi = -Infinity;
    values.forEach(function (v) { if (v !== null && isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); } });
    if (!isFinite(lo)) return [0, 1];
    if (lo === hi) { lo -= 1; hi += 1; }
    const p = (hi - lo) * (pad || 0);
    return [lo - p, hi + p];
  }

  // options: width, height, x {label, min, max, band}, y {label, min, max}, series
  // [{type: 'line'|'bars'|'points', data: [[x, y]...], color, colors, label, symbol}],
  // hlines [{y, color, label, dash}], empty (message when nothing to plot).
  function chart(container, o) {
    container.innerHTML = '';
    const W = o.width || 640, H = o.height || 240;
    const m = { l: 58, r: 16, t: o.series.some(function (s) { return s.label; }) ? 26 : 12, b: 40 };
    const svg = el('svg', { viewBox: '0 0 ' + W + ' ' + H, role: 'img' }, container);
    if (o.ariaLabel) svg.setAttribute('aria-label', o.ariaLabel);
    const xs = [], ys = [];
    o.series.forEach(function (s) { s.data.forEach(function (d) { xs.push(d[0]); ys.push(d[1]); }); });
    (o.hlines || []).forEach(function (h) { ys.push(h.y); });
    const band = o.x.band || 0;
    let [x0, x1] = extent(xs, 0);
    x0 = o.x.min !== undefined ? o.x.min : x0 - band / 2;
    x1 = o.x.max !== undefined ? o.x.max : x1 + band / 2;
    let [y0, y1] = extent(ys, 0.08);
    if (o.y.min !== undefined) y0 = o.y.min;
    if (o.y.max !== undefined) y1 = o.y.max;
    if (o.y.includeZero) { y0 = Math.min(y0, 0); y1 = Math.max(y1, 0); }
    const X = function (v) { return m.l + (v - x0) / (x1 - x0) * (W - m.l - m.r); };
    const Y = function (v) { return H - m.b - (v - y0) / (y1 - y0) * (H - m.t - m.b); };
    const axis = el('g', { class: 'axis' }, svg);
    ticks(y0, y1, 5).forEach(function (v) {
      el('line', { x1: m.l, x2: W - m.r, y1: Y(v), y2: Y(v), class: 'gridline' }, svg);
      text(axis, m.l - 6, Y(v) + 4, fmt(v), { 'text-anchor': 'end' });
    });
    (o.x.ticks || ticks(x0, x1, 8)).forEach(function (v) {
      el('line', { x1: X(v), x2: X(v), y1: H - m.b, y2: H - m.b + 4 }, axis);
      text(axis, X(v), H - m.b + 16, fmt(v), { 'text-anchor': 'middle' });
    });
    el('line', { x1: m.l, x2: W - m.r, y1: H - m.b, y2: H - m.b }, axis);
    el('line', { x1: m.l, x2: m.l, y1: m.t, y2: H - m.b }, axis);
    text(axis, (m.l + W - m.r) / 2, H - 6, o.x.label || '', { 'text-anchor': 'middle' });
    text(axis, 12, (m.t + H - m.b) / 2, o.y.label || '', { 'text-anchor': 'middle', transform: 'rotate(-90 12 ' + (m.t + H - m.b) / 2 + ')' });
    (o.hlines || []).forEach(function (h) {
      el('line', { x1: m.l, x2: W - m.r, y1: Y(h.y), y2: Y(h.y), stroke: h.color, 'stroke-dasharray': h.dash || '', 'stroke-width': 1.2 }, svg);
      if (h.label) text(svg, m.l + 4, Y(h.y) - 4, h.label, { 'text-anchor': 'start', fill: h.color });
    });
    const plot = el('g', {}, svg);
    let legendX = m.l;
    o.series.forEach(function (s) {
      const color = s.color || '#1f6feb';
      if (s.type === 'bars') {
        const w = Math.max(2, (X(x0 + band) - X(x0)) * 0.8);
        s.data.forEach(function (d, i) {
          if (d[1] === null) return;
          const top = Math.min(Y(d[1]), Y(0)), h = Math.max(1, Math.abs(Y(d[1]) - Y(0)));
          const r = el('rect', { x: X(d[0]) - w / 2, y: top, width: w, height: h, fill: (s.colors && s.colors[i]) || color }, plot);
          if (s.titles) el('title', {}, r).textContent = s.titles[i];
        });
      } else if (s.type === 'points') {
        s.data.forEach(function (d, i) {
          const g = el('g', { transform: 'translate(' + X(d[0]) + ',' + Y(d[1]) + ')' }, plot);
          if (s.symbol === 'cross') {
            el('path', { d: 'M-4,-4L4,4M-4,4L4,-4', stroke: color, 'stroke-width': 2 }, g);
          } else {
            el('circle', { r: 4.5, fill: color, stroke: "#fff", "stroke-width": 1 }, g);
          }
          if (s.titles) el('title', {}, g).textContent = s.titles[i];
        });
      } else {
        let dpath = '', pen = false;
        s.data.forEach(function (d) {
          if (d[1] === null || !isFinite(d[1])) { pen = false; return; }
          dpath += (pen ? 'L' : 'M') + X(d[0]).toFixed(1) + ',' + Y(Math.max(y0, Math.min(y1, d[1]))).toFixed(1);
          pen = true;
        });
        el('path', { d: dpath, fill: 'none', stroke: color, 'stroke-width': s.width || 2, 'stroke-dasharray': s.dash || '' }, plot);
      }
      if (s.label) {
        el('rect', { x: legendX, y: 8, width: 10, height: 10, fill: color, rx: 2 }, svg);
        const t = text(svg, legendX + 14, 17, s.label, { class: 'title' });
        legendX += 24 + 6.5 * s.label.length;
        void t;
      }
    });
    if (o.empty && !xs.length) text(svg, W / 2, H / 2, o.empty, { 'text-anchor': 'middle', class: 'empty' });
    const cursor = el('line', { y1: m.t, y2: H - m.b, stroke: '#1d2330', 'stroke-width': 1, 'stroke-dasharray': '3 3', visibility: 'hidden' }, svg);
    return {
      svg: svg,
      setCursor: function (x) {
        cursor.setAttribute('x1', X(x));
        cursor.setAttribute('x2', X(x));
        cursor.setAttribute('visibility', 'visible');
      },
      onClick: function (handler) {
        svg.style.cursor = 'pointer';
        svg.addEventListener('click', function (ev) {
          const r = svg.getBoundingClientRect();
          const px = (ev.clientX - r.left) / r.width * W;
          handler(x0 + (px - m.l) / (W - m.l - m.r) * (x1 - x0));
        });
      }
    };
  }

  function escapeHtml(s) {
    return String(s).replace(/[&<>"']/g, function (c) {
      return { '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' }[c];
    });
  }

  function num(v, digits) {
    if (v === null || v === undefined || (typeof v === 'number' && !isFinite(v))) return '\u2013';
    return typeof v === 'number' ? v.toFixed(digits === undefined ? 1 : digits) : String(v);
  }

  window.NG = { chart: chart, escapeHtml: escapeHtml, num: num, fmt: fmt };
})();
