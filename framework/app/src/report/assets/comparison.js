// comparison.html: the table of `narrowgap compare` and its charts, from the
// embedded comparison.json.
(function () {
  'use strict';
  const data = JSON.parse(document.getElementById('narrowgap-data').textContent);
  const $ = function (id) { return document.getElementById(id); };
  const num = NG.num, esc = NG.escapeHtml;
  document.title = 'narrowgap compare: ' + data.study;
  $('study-name').textContent = data.study + ': stacks compared';
  const stacks = data.stacks || [], runs = data.runs || [];
  const cell = function (s, d) {
    return s.median === null ? '\u2013' : num(s.median, d) + ' <span class="hint">[' + num(s.min, d) + ', ' + num(s.max, d) + ']</span>';
  };
  $('stacks').innerHTML = '<tr><th>stack</th><th>success</th><th>time s</th><th>depth mm</th><th>goal clearance mm</th><th>least clearance mm</th></tr>' +
    stacks.map(function (s) {
      return '<tr><td>' + esc(s.stack) + '</td><td>' + s.successes + '/' + s.runs + '</td><td>' + cell(s.time_s, 2) + '</td><td>' +
        cell(s.insertion_depth, 1) + '</td><td>' + cell(s.goal_clearance, 2) + '</td><td>' + cell(s.min_clearance, 2) + '</td></tr>';
    }).join('');
  const palette = ['#1f6feb', '#1a7f37', '#b25e09', '#6e40c9', '#cf222e', '#0a7ea4'];
  const ticks = stacks.map(function (s, i) { return i; });
  function perStack(id, label, pick, yopts) {
    const series = [];
    stacks.forEach(function (s, i) {
      const values = runs.filter(function (r) { return r.stack === s.stack; }).map(pick).filter(function (v) { return v !== null && v !== undefined; });
      series.push({ type: 'points', color: palette[i % palette.length], data: values.map(function (v) { return [i, v]; }),
        titles: values.map(function (v) { return s.stack + ': ' + v; }) });
    });
    const c = NG.chart($(id), Object.assign({ width: 520, height: 220, x: { label: '', min: -0.5, max: stacks.length - 0.5, ticks: [] },
      y: Object.assign({ label: label }, yopts || {}), series: series, empty: 'no successful run' }));
    const axis = c.svg.querySelector('.axis');
    stacks.forEach(function (s, i) {  // stack names under their columns
      const t = document.createElementNS('http://www.w3.org/2000/svg', 'text');
      const x0 = 58, x1 = 520 - 16;
      t.setAttribute('x', x0 + (i + 0.5) / stacks.length * (x1 - x0));
      t.setAttribute('y', 220 - 24);
      t.setAttribute('text-anchor', 'middle');
      t.textContent = s.stack;
      axis.appendChild(t);
    });
    void ticks;
  }
  NG.chart($('success-chart'), {
    width: 520, height: 220, x: { label: '', min: -0.5, max: stacks.length - 0.5, band: 1, ticks: [] }, y: { label: 'success rate', min: 0, max: 1 },
    series: [{ type: 'bars', data: stacks.map(function (s, i) { return [i, s.success_rate]; }),
      colors: stacks.map(function (s, i) { return palette[i % palette.length]; }),
      titles: stacks.map(function (s) { return s.stack + ': ' + s.successes + '/' + s.runs; }) }]
  });
  (function () {  // stack names under the success bars
    const svg = $('success-chart').querySelector('svg');
    stacks.forEach(function (s, i) {
      const t = document.createElementNS('http://www.w3.org/2000/svg', 'text');
      t.setAttribute('x', 58 + (i + 0.5) / stacks.length * (520 - 16 - 58));
      t.setAttribute('y', 220 - 24);
      t.setAttribute('text-anchor', 'middle');
      t.textContent = s.stack;
      svg.appendChild(t);
    });
  })();
  perStack('time-chart', 'seconds', function (r) { return r.time_s; }, { includeZero: true });
  perStack('depth-chart', 'mm past p_T', function (r) { return r.status === 'success' ? r.insertion_depth : null; });
  perStack('clearance-chart', 'mm', function (r) { return r.status === 'success' ? r.min_clearance : null; });
  $('runs').innerHTML = '<tr><th>stack</th><th>seed</th><th>status</th><th>time s</th><th>depth mm</th><th>goal clearance mm</th><th>least clearance mm</th><th>report</th></tr>' +
    runs.map(function (r) {
      return '<tr><td>' + esc(r.stack) + '</td><td>' + r.seed + '</td><td class="' + (r.status === 'success' ? 'ok' : 'bad') + '">' + esc(r.status) +
        (r.reason ? '<br><span class="hint">' + esc(r.reason) + '</span>' : '') + '</td><td>' + num(r.time_s, 2) + '</td><td>' +
        num(r.insertion_depth) + '</td><td>' + num(r.goal_clearance, 2) + '</td><td>' + num(r.min_clearance, 2) + '</td><td>' +
        (r.report ? '<a href="' + esc(r.report) + '">report.html</a>' : '') + '</td></tr>';
    }).join('');
})();
