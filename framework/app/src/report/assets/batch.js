// batch.html: the table of `narrowgap batch`, study by study, and its
// coverage chart, from the embedded batch.json.
(function () {
  'use strict';
  const data = JSON.parse(document.getElementById('narrowgap-data').textContent);
  const $ = function (id) { return document.getElementById(id); };
  const num = NG.num, esc = NG.escapeHtml;
  const summary = data.summary || [], cases = data.cases || [];
  const studies = (data.batch && data.batch.studies) || [];
  const ok = cases.filter(function (c) { return c.status === 'success'; }).length;
  document.title = 'narrowgap batch: ' + studies.length + ' studies';
  $('batch-name').textContent = 'narrowgap batch: ' + studies.length + ' studies, ' + cases.length + ' cases';
  $('batch-summary').textContent = ok + ' of ' + cases.length + ' cases succeed (' + (data.batch ? data.batch.seeds : 1) +
    ' seeds per study and stack).';
  const palette = ['#1f6feb', '#1a7f37', '#b25e09', '#6e40c9', '#cf222e', '#0a7ea4'];
  const stacks = [];
  summary.forEach(function (s) { if (stacks.indexOf(s.stack) < 0) stacks.push(s.stack); });
  const width = Math.max(520, 60 * summary.length + 80);
  NG.chart($('coverage-chart'), {
    width: width, height: 240, x: { label: '', min: -0.5, max: summary.length - 0.5, band: 1, ticks: [] },
    y: { label: 'share succeeding', min: 0, max: 1 },
    series: [{ type: 'bars', data: summary.map(function (s, i) { return [i, s.success_rate]; }),
      colors: summary.map(function (s) { return palette[stacks.indexOf(s.stack) % palette.length]; }),
      titles: summary.map(function (s) { return s.study + ' on ' + s.stack + ': ' + s.successes + '/' + s.cases; }) }]
  });
  (function () {  // study names under the bars
    const svg = $('coverage-chart').querySelector('svg');
    summary.forEach(function (s, i) {
      const t = document.createElementNS('http://www.w3.org/2000/svg', 'text');
      t.setAttribute('x', 58 + (i + 0.5) / summary.length * (width - 16 - 58));
      t.setAttribute('y', 240 - 24);
      t.setAttribute('text-anchor', 'middle');
      t.textContent = s.study + (stacks.length > 1 ? ' (' + s.stack + ')' : '');
      svg.appendChild(t);
    });
  })();
  const cell = function (s, d) {
    return s.median === null ? '\u2013' : num(s.median, d) + ' <span class="hint">[' + num(s.min, d) + ', ' + num(s.max, d) + ']</span>';
  };
  $('studies').innerHTML = studies.map(function (name) {
    const rows = summary.filter(function (s) { return s.study === name; });
    const mine = cases.filter(function (c) { return c.study === name; });
    return '<section class="panel span6"><h2>' + esc(name) + '</h2><table class="grid"><tr><th>stack</th><th>success</th>' +
      '<th>no plan</th><th>time limit</th><th>error</th><th>time s</th><th>depth mm</th><th>least clearance mm</th></tr>' +
      rows.map(function (s) {
        return '<tr><td>' + esc(s.stack) + '</td><td>' + s.successes + '/' + s.cases + '</td><td>' + s.no_plan + '</td><td>' +
          s.time_limit + '</td><td>' + s.errors + '</td><td>' + cell(s.time_s, 2) + '</td><td>' + cell(s.insertion_depth, 1) +
          '</td><td>' + cell(s.min_clearance, 2) + '</td></tr>';
      }).join('') + '</table><table class="grid"><tr><th>stack</th><th>seed</th><th>status</th><th>time s</th><th>depth mm</th>' +
      '<th>least clearance mm</th><th>report</th></tr>' +
      mine.map(function (c) {
        return '<tr><td>' + esc(c.stack) + '</td><td>' + c.seed + '</td><td class="' + (c.status === 'success' ? 'ok' : 'bad') + '">' +
          esc(c.status) + (c.reason ? '<br><span class="hint">' + esc(c.reason) + '</span>' : '') + '</td><td>' + num(c.time_s, 2) +
          '</td><td>' + num(c.insertion_depth) + '</td><td>' + num(c.min_clearance, 2) + '</td><td>' +
          (c.report ? '<a href="' + esc(c.report) + '">report.html</a>' : '') + '</td></tr>';
      }).join('') + '</table></section>';
  }).join('');
})();
