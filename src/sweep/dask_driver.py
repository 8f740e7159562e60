"""wheelload's Dask driver: the runs of a sweep as tasks on a dask.distributed cluster.

Started by `wheelload sweep --dask ADDRESS` with a JSON config on stdin: {"address", "binary", "spec", "runs",
"retries"}. The runs go in tasks of a few each (about four tasks per worker thread: a task costs a process start,
some 10 ms, which a run of a short manoeuvre does not dwarf); a task runs the wheelload binary on a worker (`sweep
SPEC --worker-run N,M,...`: each run's row as a JSON line on stdout, nothing written). The binary is shipped to the
workers once (scattered), so a worker needs only the spec and the files it names at the same path. The rows are
printed as their tasks finish; a task whose worker dies is run again elsewhere (Dask's retries).
"""
import hashlib
import json
import os
import subprocess
import sys
import tempfile
import uuid

from dask.distributed import Client, as_completed


def _binary(data, digest):
    """The shipped binary on this worker's disk (written once per worker machine and binary)."""
    path = os.path.join(tempfile.gettempdir(), f"wheelload-{digest[:16]}", "wheelload")
    if not os.path.exists(path):
        os.makedirs(os.path.dirname(path), exist_ok=True)
        tmp = f"{path}.{os.getpid()}.{uuid.uuid4().hex}"
        with open(tmp, "wb") as f:
            f.write(data)
        os.chmod(tmp, 0o755)
        os.replace(tmp, path)
    return path


def run_chunk(data, digest, spec, runs):
    out = subprocess.run([_binary(data, digest), "sweep", spec, "--worker-run", ",".join(map(str, runs))], capture_output=True, text=True)
    if out.returncode != 0:
        raise RuntimeError(out.stderr.strip() or f"exit status {out.returncode}")
    return out.stdout


def main():
    cfg = json.load(sys.stdin)
    with Client(cfg["address"]) as client:
        with open(cfg["binary"], "rb") as f:
            data = f.read()
        digest = hashlib.sha256(data).hexdigest()
        shipped = client.scatter(data, broadcast=True)
        batch = uuid.uuid4().hex[:12]
        runs = cfg["runs"]
        threads = max(1, sum(client.nthreads().values()))
        size = max(1, -(-len(runs) // (4 * threads)))
        futures, chunks = [], {}
        for k in range(0, len(runs), size):
            chunk = runs[k : k + size]
            fut = client.submit(run_chunk, shipped, digest, cfg["spec"], chunk, key=f"wheelload-{batch}-runs-{chunk[0]}", retries=cfg["retries"], pure=False)
            futures.append(fut)
            chunks[fut.key] = chunk
        for fut in as_completed(futures):
            try:
                text = fut.result()
            except Exception as e:  # the cluster's failure, not the runs': they become failed rows
                text = "\n".join(json.dumps({"cluster_error": f"{type(e).__name__}: {e}", "run": r}) for r in chunks[fut.key])
            print(text.strip(), flush=True)


if __name__ == "__main__":
    main()
