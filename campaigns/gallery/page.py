"""The page: ``DIR/index.html`` and ``DIR/assets/``, offline (no network, no CDN, no font).

Every number on the page is read from a run or campaign made by this build
(``build.Gallery``) and names its source; the verdicts are computed here from those
numbers by the claims files' rules (``verdict.judge``).  ``DIR/gallery.json`` holds the
same verdicts and numbers as data.
"""
import html
import json
import shutil
import time
from pathlib import Path

from neuroadapt.campaigns.gallery import figures
from neuroadapt.campaigns.gallery.claims import Images, Overlay
from neuroadapt.campaigns.gallery.verdict import fmt_value, judge

ROOT = Path(__file__).resolve().parents[2]
DOCS = ROOT / "docs"
CSS = (Path(__file__).resolve().parent / "style.css")
VERDICT_CLASS = {"reproduced": "ok", "partly": "partly", "not reproduced": "no", "not run": "none"}


def e(text) -> str:
    return html.escape(str(text), quote=True)


class Assets:
    """Copies files into DIR/assets/ and hands back their relative paths."""

    def __init__(self, out: Path):
        self.out = Path(out)
        self.root = self.out / "assets"
        if self.root.exists():
            shutil.rmtree(self.root)
        self.root.mkdir(parents=True)

    def copy(self, src: Path, rel: str):
        src = Path(src)
        if not src.is_file():
            return None
        dst = self.root / rel
        dst.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(src, dst)
        return f"assets/{rel}"

    def path(self, rel: str) -> Path:
        p = self.root / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        return p

    def size(self) -> int:
        return sum(p.stat().st_size for p in self.root.rglob("*") if p.is_file())


def _docs_link(assets: Assets, page: str, cache: dict) -> str:
    """A link to a docs/ page, copied into the assets (plain Markdown, readable offline)."""
    if not page:
        return ""
    name, _, anchor = page.partition("#")
    if name not in cache:
        cache[name] = assets.copy(DOCS / name, f"docs/{name}")
    href = cache[name]
    label = f"docs/{name}" + (f" ({anchor.replace('-', ' ')})" if anchor else "")
    return f'<a href="{e(href)}">{e(label)}</a>' if href else f"<code>{e(label)}</code>"


def _ref_html(v, unit: str, run_ids: dict) -> str:
    if v is None:
        return "-"
    if not v.made:
        return f'<span class="na">not made</span><div class="src">{e(v.ref)}</div>'
    val = fmt_value(v.value)
    anchor = run_ids.get(v.source)
    src = (f'<a href="#{anchor}">{e(v.ref)}</a>' if anchor else e(v.ref))
    return f'<b>{e(val)}</b>{(" " + e(unit)) if unit and v.value is not None else ""}<div class="src">{src}</div>'


def _img(src: str, alt: str, caption: str = "", cls: str = "") -> str:
    return (f'<figure class="{cls}"><a href="{e(src)}"><img src="{e(src)}" alt="{e(alt)}" loading="eager"></a>'
            + (f"<figcaption>{caption}</figcaption>" if caption else "") + "</figure>")


def _rule_html(c) -> str:
    parts = [f"reproduced if {c.rule.reproduced}"] + ([f"partly if {c.rule.partly}"] if c.rule.partly else [])
    return f'<div class="rule">{"; ".join(e(x) for x in parts)}</div>'


def _claims_table(paper, g, assets, docs_cache, run_ids) -> tuple[str, list]:
    rows, data = [], []
    for i, c in enumerate(paper.claims, 1):
        v = judge(c, g.runs, {n: r.table for n, r in g.campaigns.items() if r.table})
        cls = VERDICT_CLASS[v.verdict]
        extra = "".join(f'<div class="src">{e(k)} = {e(fmt_value(x.value))} ({e(x.ref)})</div>'
                        for k, x in v.values.items())
        rows.append(
            f'<tr class="v-{cls}"><td>{i}</td><td>{e(c.where)}</td><td>{e(c.claim)}</td>'
            f"<td>{e(c.paper)}</td><td>{_ref_html(v.ours, c.unit, run_ids)}{extra}</td>"
            f"<td>{_ref_html(v.baseline, c.unit, run_ids) if v.baseline else '-'}</td>"
            f'<td><span class="badge {cls}">{e(v.verdict)}</span>{_rule_html(c)}</td>'
            f'<td>{e(v.why)} {_docs_link(assets, c.docs, docs_cache)}</td></tr>')
        data.append({"where": c.where, "claim": c.claim, "paper": c.paper, "verdict": v.verdict,
                     "why": v.why, "ours": {"ref": v.ours.ref, "value": v.ours.value},
                     "baseline": ({"ref": v.baseline.ref, "value": v.baseline.value} if v.baseline else None),
                     "values": {k: {"ref": x.ref, "value": x.value} for k, x in v.values.items()}})
    head = ("<tr><th>#</th><th>where</th><th>claim</th><th>paper</th><th>ours (run:key)</th>"
            "<th>baseline</th><th>verdict</th><th>why</th></tr>")
    return (f'<table class="claims" id="claims-{e(paper.paper)}"><thead>{head}</thead>'
            f'<tbody>{"".join(rows)}</tbody></table>'), data


def _run_dir(g, name):
    return (g.out / "runs" / name) if name in g.runs else None


def _figures(paper, g, assets) -> str:
    parts = []
    dirs = {n: _run_dir(g, n) for n in g.runs}
    for k, f in enumerate(paper.figures):
        if isinstance(f, Overlay):
            rel = f"figures/{paper.paper}-{k:02d}.png"
            try:
                path, note = figures.overlay(f, dirs, assets.path(rel))
            except (ValueError, KeyError, OSError) as exc:     # the page is drawn anyway
                path, note = None, f"not drawn: {type(exc).__name__}: {exc}"
            if path is None:
                parts.append(f'<div class="missing"><b>{e(f.title)}</b>: {e(note)}</div>')
                continue
            cap = f"<b>{e(f.title)}</b>" + (f". <span class='note'>{e(f.note)}</span>" if f.note else "") \
                + (f". <span class='note'>{e(note)}</span>" if note else "") \
                + f". <span class='src'>Drawn from the timeseries.npz of {', '.join(e(r) for r in f.runs)}.</span>"
            parts.append(f'<div class="figrow one">{_img("assets/" + rel, f.title, cap, "wide")}</div>')
        elif isinstance(f, Images):
            cells = []
            for r in f.runs:
                src = dirs.get(r)
                rel = assets.copy(src / f.file, f"runs/{r}/{f.file}") if src is not None else None
                if rel:
                    cells.append(_img(rel, f"{r} {f.file}", f"<b>{e(r)}</b>: {e(f.file)}"))
                else:
                    cells.append(f'<div class="missing">{e(r)}: {e(f.file)} not made in this build</div>')
            parts.append(f'<h4>{e(f.title)}</h4>' + (f"<p class='note'>{e(f.note)}</p>" if f.note else "")
                         + f'<div class="figrow">{"".join(cells)}</div>')
    return "\n".join(parts) or '<p class="missing">no figures listed</p>'


def _diagrams(paper, g, assets) -> str:
    parts = []
    for r in paper.diagrams:
        d = _run_dir(g, r)
        if d is None:
            parts.append(f'<p class="missing">{e(r)}: not made in this build</p>')
            continue
        svg = assets.copy(d / "diagram.svg", f"runs/{r}/diagram.svg")
        if svg:
            parts.append(f'<figure class="diagram"><a href="{e(svg)}"><img src="{e(svg)}" '
                         f'alt="block diagram of {e(r)}"></a><figcaption>{e(r)}: diagram.svg '
                         f'(open it for full size)</figcaption></figure>')
        elif (d / "diagram.dot").exists():
            dot = (d / "diagram.dot").read_text()
            parts.append(f"<p>{e(r)}: graphviz <code>dot</code> was not found when the run was made; "
                         f"the diagram's .dot source:</p><pre class='dot'>{e(dot)}</pre>")
        else:
            parts.append(f'<p class="missing">{e(r)}: no diagram written</p>')
    return "\n".join(parts)


def _replays(paper, g, assets) -> str:
    parts = []
    for r in paper.replays:
        d = _run_dir(g, r)
        rel = assets.copy(d / "replay.html", f"replays/{r}.html") if d is not None else None
        if not rel:
            parts.append(f'<p class="missing">{e(r)}: no replay.html in this build</p>')
            continue
        size = (assets.root / rel[len('assets/'):]).stat().st_size / 1e6
        parts.append(f'<div class="replay"><a href="{e(rel)}" target="_blank">open the 3-D replay of '
                     f'<b>{e(r)}</b></a> ({size:.1f} MB, offline Meshcat) '
                     f'<button type="button" data-src="{e(rel)}" class="show-replay">show it here</button>'
                     f'<div class="replay-frame"></div></div>')
    return "\n".join(parts)


def _stats_table(table: list[dict], metrics: list[str]) -> str:
    """One row per controller: status ok / samples, then mean ± std [min, max] per metric."""
    per = [figures.ablation_stats(table, m) for m in metrics]
    if not per:
        return ""
    rows = []
    for k, s0 in enumerate(per[0]):
        cells = "".join(f"<td>{e(fmt_value(st[k]['mean']))} ± {e(fmt_value(st[k]['std']))} "
                        f"<span class='src'>[{e(fmt_value(st[k]['min']))}, {e(fmt_value(st[k]['max']))}]</span></td>"
                        for st in per)
        rows.append(f"<tr><td>{e(s0['controller'])}</td><td>{s0['n_ok']}/{s0['n']}</td>{cells}</tr>")
    head = "".join(f"<th>{e(m)}<br><span class='src'>mean ± std [min, max]</span></th>" for m in metrics)
    return (f'<table class="stats"><thead><tr><th>controller</th><th>status ok</th>{head}</tr></thead>'
            f"<tbody>{''.join(rows)}</tbody></table>")


def _sample_note(res, markup: bool = True) -> str:
    n = len(res.table)
    total = res.info.get("samples_total")
    if res.samples is not None and total and n < total:
        if not markup:
            return f"the first {n} of its {total} samples"
        return (f"the first {n} of its {total} samples (the limit this build set: "
                f"<code>samples</code> / <code>quick_samples</code> in the claims file, or the quick "
                f"form's ablation draws)")
    return f"all {n} samples"


def _campaign_block(res, assets, role) -> str:
    name = res.name
    if res.error:
        return f'<div class="campaign"><h4>{e(name)}</h4><p class="missing">not built: {e(res.error)}</p></div>'
    spec = res.spec
    desc = e(spec.description) if spec is not None else ""
    info = res.info
    head = (f'<div class="campaign" id="campaign-{e(name)}"><h4>{e(name)}</h4><p>{desc}</p>'
            f"<p class='src'>campaign <code>campaigns/{e(name)}.yaml</code>: {_sample_note(res)}, "
            f"{e(info.get('engine'))}, {info.get('workers')} worker{'s' if info.get('workers') != 1 else ''}, "
            f"{e(fmt_value(info.get('elapsed_s')))} s"
            + (f", {info.get('resumed')} resumed" if info.get("resumed") else "") + "</p>")
    body = []
    metrics = list(spec.metrics) if spec is not None else []
    if role == "ablation":
        rel = f"campaigns/{name}/ablation.png"
        chart = figures.ablation_chart(name, res.table, metrics, assets.path(rel),
                                       note=_sample_note(res, markup=False))
        if chart is not None:
            body.append(_img("assets/" + rel, f"ablation {name}", f"ablation chart of {e(name)}", "wide"))
        else:
            body.append('<p class="missing">no numeric metric to chart</p>')
        body.append(_stats_table(res.table, metrics[:3]))
    else:
        ctrls = list(dict.fromkeys(r["controller"] for r in res.table))
        rows = []
        for c in ctrls:
            rs = [r for r in res.table if r["controller"] == c]
            ok = sum(r["status"] == "ok" for r in rs)
            succ = sum(bool(r["success"]) for r in rs)
            rows.append(f"<tr><td>{e(c)}</td><td>{len(rs)}</td><td>{ok}</td><td>{succ} "
                        f"({100 * succ / len(rs):.0f} %)</td></tr>")
        body.append("<table class='stats'><thead><tr><th>controller</th><th>samples</th><th>status ok</th>"
                    f"<th>success</th></tr></thead><tbody>{''.join(rows)}</tbody></table>")
    imgs = []
    for f in res.figures:
        rel = assets.copy(f, f"campaigns/{name}/{Path(f).name}")
        if rel:
            imgs.append(_img(rel, f"{name} {Path(f).stem}", e(Path(f).stem)))
    if imgs:
        body.append(f'<div class="figrow">{"".join(imgs)}</div>')
    return head + "\n".join(body) + "</div>"


def _campaigns(paper, g, assets, role) -> str:
    items = [(n, r) for n, r, _ in g.planned_campaigns.get(paper.paper, []) if r == role]
    if not items:
        if role == "ablation":
            return ('<p class="missing">not built: no <code>campaigns/*-ablation.yaml</code> for this '
                    f"paper's families ({', '.join(e(f) for f in paper.families)}) in this commit.</p>")
        return '<p class="missing">no envelope campaign for this paper.</p>'
    return "\n".join(_campaign_block(g.campaigns[n], assets, role) for n, _ in items)


def _runs_table(names, g, run_ids, assets) -> str:
    rows = []
    for n in names:
        d = g.run_defs.get(n)
        rec = g.runs.get(n)
        if d is None:
            rows.append(f"<tr><td><code>{e(n)}</code></td><td colspan=6 class='na'>not run by --quick "
                        f"(the full gallery runs it)</td></tr>")
            continue
        if rec is None:
            rows.append(f"<tr id='{run_ids[n]}'><td><code>{e(n)}</code></td><td colspan=6 class='na'>"
                        f"no record</td></tr>")
            continue
        m = rec.get("metrics") or {}
        mj = assets.copy(g.out / "runs" / n / "metrics.json", f"runs/{n}/metrics.json")
        links = (f'<a href="{e(mj)}">metrics.json</a>' if mj else "") + \
            (f' · <a href="runs/{e(n)}/report.md">report.md</a>' if (g.out / "runs" / n / "report.md").exists() else "")
        st = rec.get("status")
        rows.append(f"<tr id='{run_ids[n]}'><td><code>{e(n)}</code></td>"
                    f"<td>{', '.join('<code>' + e(o) + '</code>' for o in d.overrides) or '-'}</td>"
                    f"<td class='st-{e(st)}'>{e(st)}{(': ' + e(rec.get('reason'))) if rec.get('reason') else ''}</td>"
                    f"<td>{e(fmt_value(m.get('sim_time_s')))}</td><td>{e(fmt_value(rec.get('sample_time_s')))}</td>"
                    f"<td>{links}</td></tr>")
    return ("<table class='runs'><thead><tr><th>scenario (neuroadapt run NAME)</th><th>overrides</th>"
            "<th>status</th><th>sim time [s]</th><th>wall, with artifacts [s]</th><th>files</th></tr></thead>"
            f"<tbody>{''.join(rows)}</tbody></table>")


SCRIPT = """
document.querySelectorAll('button.show-replay').forEach(function (b) {
  b.addEventListener('click', function () {
    var box = b.parentNode.querySelector('.replay-frame');
    if (box.firstChild) { box.innerHTML = ''; b.textContent = 'show it here'; return; }
    var f = document.createElement('iframe');
    f.src = b.getAttribute('data-src'); f.title = '3-D replay';
    box.appendChild(f); b.textContent = 'hide';
  });
});
"""


def write_page(g, prov: dict, t0: float) -> Path:
    out = Path(g.out)
    assets = Assets(out)
    docs_cache = {}
    run_ids = {n: f"run-{n}" for p in g.papers for n in [r.name for r in p.runs]}
    sections, nav, summary_rows, data = [], [], [], {"papers": []}
    for p in g.papers:
        table, claims = _claims_table(p, g, assets, docs_cache, run_ids)
        counts = {k: sum(c["verdict"] == k for c in claims) for k in VERDICT_CLASS}
        sid = f"paper-{p.paper}"
        nav.append(f'<a href="#{sid}">{e(p.paper)} {e(p.title.split(":")[0])}</a>')
        summary_rows.append(
            f"<tr><td><a href='#{sid}'>{e(p.paper)}</a></td><td>{e(p.title)}</td>"
            + "".join(f"<td class='n-{VERDICT_CLASS[k]}'>{counts[k]}</td>" for k in VERDICT_CLASS) + "</tr>")
        docs = ", ".join(_docs_link(assets, d, docs_cache) for d in p.docs)
        sections.append(f"""
<section class="paper" id="{sid}">
<h2>Paper {e(p.paper)}: {e(p.title)}</h2>
<p class="source">{e(p.source)}. {e(p.summary)} Design pages: {docs}.</p>
<h3>Claims</h3>
{table}
<h3>Key figures: ours beside the baseline</h3>
{_figures(p, g, assets)}
<h3>Block diagram</h3>
{_diagrams(p, g, assets) or '<p class="missing">none listed</p>'}
{('<h3>3-D replay</h3>' + _replays(p, g, assets)) if p.replays else ''}
<h3>Ablations: which part earns its place</h3>
{_campaigns(p, g, assets, 'ablation')}
<h3>Campaign envelopes</h3>
{_campaigns(p, g, assets, 'envelope')}
<h3>Runs behind this section</h3>
{_runs_table([r.name for r in p.runs], g, run_ids, assets)}
</section>""")
        data["papers"].append({"paper": p.paper, "title": p.title, "claims": claims, "counts": counts})
    elapsed = time.perf_counter() - t0
    quick_note = ""
    if g.quick:
        quick_note = ("<p class='quick'><b>Quick form</b> (<code>--quick</code>): only the runs marked "
                      "<code>quick</code> in the claims files, with their <code>quick_set</code> overrides "
                      "(listed in each section's run table); envelope campaigns run their first "
                      "<code>quick_samples</code> samples and ablations their first draws (each campaign "
                      "says how many). Verdicts marked <i>not run</i> need the full gallery; "
                      "campaign numbers from a few samples are a smoke test, not the reproduction.</p>")
    total_runs = len(g.runs)
    n_bad = sum(r.get("status") != "ok" for r in g.runs.values())
    cpu = sum((r.get("cpu_time_s") or 0) for r in g.runs.values()) + sum(
        (row.get("cpu_time_s") or 0) for c in g.campaigns.values() for row in c.table)
    css = CSS.read_text()
    body_html = "\n".join(sections)
    html_head = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>neuroadapt reproduction gallery{' (quick form)' if g.quick else ''}</title>
<style>{css}</style></head>
<body>
<nav id="contents"><b>neuroadapt gallery</b> {' '.join(nav)} <a href="#made">how it was made</a></nav>
<header>
<h1>Reproduction gallery{' <span class="quickmark">quick form</span>' if g.quick else ''}</h1>
<p>For each of the five papers: what it claims, what comes out here, and what a non-learning
baseline does. Every number is read from a run named beside it (<code>RUN:KEY</code> is key
<code>KEY</code> of that run's <code>metrics.json</code>; <code>campaign/NAME/CONTROLLER:STAT</code>
a statistic over a campaign's samples). The verdicts are computed from those numbers at build time
by the rules in <code>campaigns/gallery/claims/NNN.yaml</code>.</p>
{quick_note}
<table class="prov">
<tr><th>commit</th><td><code>{e(prov['commit'])}</code>{' (working tree had uncommitted changes)' if prov['dirty'] else ''}
 {e(prov.get('commit_date', ''))}</td></tr>
<tr><th>made</th><td>{e(g.started_utc)}</td></tr>
<tr><th>remake it</th><td><code>{e(g.command)}</code></td></tr>
<tr><th>machine</th><td>{prov['cores']} cores, {e(prov['cpu'])}; load average at start {e(prov['load_start'])};
 Python {e(prov['python'])}</td></tr>
<tr><th>time</th><td>{elapsed:.0f} s wall ({elapsed / 60:.1f} min) for the whole build, {e(g.engine)},
 {g.workers} worker{'s' if g.workers != 1 else ''}{f', {g.resumed} runs resumed' if g.resumed else ''};
 {total_runs} runs ({n_bad} not ok), {sum(len(c.table) for c in g.campaigns.values())} campaign samples,
 {cpu:.0f} s CPU in the runs and samples</td></tr>
<tr><th>size</th><td>PAGE_SIZE_MB MB (index.html + assets/)</td></tr>
</table>
<h2>Summary</h2>
<table class="summary"><thead><tr><th>paper</th><th>design</th><th>reproduced</th><th>partly</th>
<th>not reproduced</th><th>not run</th></tr></thead><tbody>{''.join(summary_rows)}</tbody></table>
</header>
"""
    footer = f"""
<footer id="made"><h2>How it was made</h2>
<p><code>{e(g.command)}</code> ran every scenario named in the claims files through the campaign
engine (<code>neuroadapt.campaigns.execute</code>: {e(g.engine)}, journal and <code>--resume</code>)
into <code>runs/NAME/</code> (all the artifacts of <code>neuroadapt run NAME</code>), then the
campaigns into <code>campaigns/NAME/</code>, then drew this page. The page and its
<code>assets/</code> folder open without a network; <code>runs/</code> and <code>campaigns/</code>
beside it hold the full outputs. <code>gallery.json</code> has the verdicts as data.</p>
</footer>
<script>{SCRIPT}</script>
</body></html>
"""
    page = html_head + body_html + footer
    page = page.replace("PAGE_SIZE_MB", f"{(assets.size() + len(page.encode())) / 1e6:.1f}")
    path = out / "index.html"
    path.write_text(page)
    size = page_bytes(out)
    data.update({"commit": prov["commit"], "made": g.started_utc, "command": g.command,
                 "quick": g.quick, "elapsed_s": round(elapsed, 1), "page_bytes": size,
                 "machine": {k: prov[k] for k in ("cores", "cpu", "load_start")},
                 "runs": {n: {"status": r.get("status"), "reason": r.get("reason"),
                              "sample_time_s": r.get("sample_time_s")} for n, r in g.runs.items()},
                 "campaigns": {n: {"samples": len(c.table), "error": c.error, "role": c.role}
                               for n, c in g.campaigns.items()}})
    (out / "gallery.json").write_text(json.dumps(data, indent=1, default=str) + "\n")
    return path


def page_bytes(out: Path) -> int:
    out = Path(out)
    return (out / "index.html").stat().st_size + sum(
        p.stat().st_size for p in (out / "assets").rglob("*") if p.is_file())

