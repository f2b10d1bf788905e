"""What the examples' grids on dask.distributed share (design_sweep.py, gait_library.py): the options of a
comma-separated grid axis and of the cluster (a LocalCluster here, or --scheduler's), the client, and the
table written whole (a temporary renamed into place)."""
import csv
import os

from dask.distributed import Client, LocalCluster


def numbers(text):
    """A grid axis from its option: comma-separated numbers."""
    return [float(v) for v in text.split(",")]


def add_cluster_options(parser, out_help):
    parser.add_argument("--out", required=True, help=out_help)
    parser.add_argument("--scheduler", help="a dask scheduler's address (default: a LocalCluster on this machine)")
    parser.add_argument("--workers", type=int, default=2, help="LocalCluster workers (default 2)")


def cluster_client(args):
    """A client of --scheduler's cluster, or of a LocalCluster of --workers processes of one thread each."""
    if args.scheduler:
        return Client(args.scheduler)
    return Client(LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True, dashboard_address=None))


def write_table(rows, columns, path):
    """rows (dicts) as CSV with these columns, a missing value empty."""
    with open(path + ".tmp", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=columns, restval="")
        writer.writeheader()
        writer.writerows(rows)
    os.replace(path + ".tmp", path)
