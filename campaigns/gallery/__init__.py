"""The reproduction gallery: every paper's claims beside our runs, baselines and ablations.

``neuroadapt gallery [--out DIR] [--workers N] [--scheduler ADDR] [--quick] [--resume]``
runs, through the campaign engine (``neuroadapt.campaigns.execute``: process pool or
Dask, journal, resume), each paper's runs named in ``claims/NNN.yaml``, its envelope
campaigns and the ablation campaigns ``campaigns/*-ablation.yaml`` whose base scenario
belongs to the paper, and writes one offline page ``DIR/index.html`` with ``DIR/assets/``.

Modules: ``claims`` (the claims files: schema and loading), ``verdict`` (number
references and the verdict rules, evaluated on the run numbers at build time),
``work`` (the unit of work: one scenario run with all its artifacts), ``build``
(running everything), ``figures`` (overlays and ablation charts drawn from the runs),
``page`` (the HTML), ``cli`` (the subcommand).
"""
