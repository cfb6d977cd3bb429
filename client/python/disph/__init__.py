"""Python client of disphd, the disph job service (docs/api.md).

    import disph
    client = disph.Client("http://127.0.0.1:8080")
    job = client.submit("schemas/examples/rti-iron-silicate-2d.json", sets={"/stop/time": 100})
    job.wait()                       # a progress bar until the job ends
    files = job.fetch(f"runs/{job.id}")    # resumable, sha256-verified
    snap = disph.open_snapshot(f"runs/{job.id}/snapshot_0005.hdf5")   # numpy arrays (needs h5py)

Standard library only; tqdm draws the progress bar when it is installed, h5py reads snapshots.
"""

from .client import Client, Job
from .errors import (ApiError, AuthenticationError, ChecksumError, ConflictError, DisphError, InvalidScenarioError,
                     JobFailedError, NotFoundError, ServiceBusyError)
from .fetch import FetchedFile
from .snapshot import Snapshot, open_snapshot
from .spec import apply_sets, load_spec

__version__ = "0.1.0"

__all__ = ["Client", "Job", "FetchedFile", "Snapshot", "open_snapshot", "apply_sets", "load_spec", "DisphError",
           "ApiError", "AuthenticationError", "NotFoundError", "ConflictError", "InvalidScenarioError",
           "ServiceBusyError", "ChecksumError", "JobFailedError", "__version__"]
