"""A towline study on a Dask cluster: every run is one task (docs/python.md, "On a Dask
cluster").

    python examples/dask_study.py                          # a LocalCluster of 2 workers
    python examples/dask_study.py --scheduler tcp://head:8786 studies/inverse-angle.toml
    python examples/dask_study.py --workers 4 --out rows.csv my-study.toml

towline plans the study (every run's scenario is read and checked before any task is
sent), each worker runs its share with ``towline.run_planned`` and sends back the run's row
(the columns of study.csv), and the rows come back in plan order. A worker builds each
vehicle state's flow field once and keeps it for the next runs in that state, so runs are
sent grouped by condition. Workers need the ``towline`` package installed (``pip install .``
on each machine, or a shared environment); study files and scenarios they name must be
readable at the same paths there.
"""

from __future__ import annotations

import argparse
import sys
from typing import Any, Optional

import towline


def run_on_dask(client, study: Optional[str] = None, set=None, vary=None) -> list[dict[str, Any]]:
    """Runs every run of ``study`` (a study file, or None for the paper study) as a task of
    Dask ``client``; returns the rows in plan order, as ``towline.study(...).rows``."""
    planned = towline.plan_study(study, set=set, vary=vary)
    # Grouped by condition, so that consecutive tasks on one worker share its flow field.
    order = sorted(range(len(planned)), key=lambda i: (planned[i]["condition"], planned[i]["varied"], i))
    futures = client.map(towline.run_planned, [planned[i] for i in order], key=[f"towline-{planned[i]['id']}" for i in order])
    rows = client.gather(futures)
    by_id = {r["id"]: r for r in rows}
    return [by_id[p["id"]] for p in planned]


def main(argv: Optional[list[str]] = None) -> int:
    from dask.distributed import Client, LocalCluster

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("study", nargs="?", help="study file (default: the bundled paper study, 240 runs)")
    ap.add_argument("--scheduler", help="address of a running Dask scheduler (default: a LocalCluster)")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster workers (default 2)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="override for every run")
    ap.add_argument("--out", help="write the rows as CSV here")
    args = ap.parse_args(argv)
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        client = Client(LocalCluster(n_workers=args.workers, threads_per_worker=1))
    with client:
        rows = run_on_dask(client, args.study, set=args.set)
    result = towline.StudyResult(rows, None, {})
    print(result)
    if args.out:
        result.to_pandas().to_csv(args.out, index=False)
    return 1 if result.failed else 0


if __name__ == "__main__":
    sys.exit(main())
