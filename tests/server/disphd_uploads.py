#!/usr/bin/python3
"""Initial conditions uploaded to a real disphd (POST /v1/files) and jobs that start from them.

usage: disphd_uploads.py DISPHD SOURCE_DIR WORK_DIR GROUP
GROUP: upload | refusals
The IC file is written with Debian's h5py in SWIFT's layout: an ideal gas (SWIFT material id 0) on a square lattice
with InternalEnergy but no Density or Temperature.
"""
import hashlib
import http.client
import io
import json
import os

import h5py
import numpy as np

from harness import WORK, Server, check, fresh, run, write_config

N, DX, C_V, T0 = 10, 0.1, 718.0, 300.0
HDF5 = {"Content-Type": "application/x-hdf5"}


def ic_bytes(n=N, material_id=0):
    """A periodic n x n lattice of gas at rest in [0, n DX]^2 as SWIFT initial conditions, in memory."""
    g = (np.arange(n) + 0.5) * DX
    x, y = np.meshgrid(g, g)
    coords = np.column_stack([x.ravel(), y.ravel(), np.zeros(n * n)])
    buf = io.BytesIO()
    with h5py.File(buf, "w") as f:
        h = f.create_group("Header")
        h.attrs["BoxSize"] = np.array([n * DX] * 3)
        h.attrs["NumPart_ThisFile"] = np.array([n * n, 0, 0, 0, 0, 0], dtype="i8")
        h.attrs["Dimension"] = np.array([2], dtype="i4")
        p = f.create_group("PartType0")
        p["Coordinates"] = coords
        p["Velocities"] = np.zeros_like(coords)
        p["Masses"] = np.full(n * n, 1.0 * DX * DX)        # density 1 kg/m^3
        p["SmoothingLength"] = np.full(n * n, 2 * 1.3 * DX / 1.897367)   # SWIFT's h: h = 1.3 dx in the run
        p["InternalEnergy"] = np.full(n * n, C_V * T0)
        p["ParticleIDs"] = np.arange(n * n, dtype="u8")
        p["MaterialIDs"] = np.full(n * n, material_id, dtype="i4")
    return buf.getvalue()


def ic_spec(reference):
    return {"name": "uploaded-gas", "dimension": 2, "domain": {"min": [0, 0], "max": [N * DX, N * DX]},
            "materials": [{"name": "air", "eos": {"type": "ideal-gas", "c_V": C_V}}],
            "initial_conditions": {"file": reference},
            "boundaries": {"x": "periodic", "y": "periodic"}, "stop": {"steps": 5}}


# ---------------------------------------------------------------------------------------------------
def upload():
    srv = Server(fresh("upload"))
    data = ic_bytes()
    sha = hashlib.sha256(data).hexdigest()
    status, h, up = srv.json("POST", "/v1/files", data, HDF5)
    check(status == 201 and up["sha256"] == sha and up["id"] == f"upload:sha256:{sha}" and up["size"] == len(data)
          and up["initial_conditions"] == up["id"] and h["location"] == f"/v1/files/{sha}",
          f"POST /v1/files -> 201 with the sha256 and the reference {up.get('id')}")
    stored = os.path.join(srv.data, "uploads", sha + ".hdf5")
    with open(stored, "rb") as f:
        check(f.read() == data, "stored under DATA/uploads/<sha256>.hdf5 as sent")
    check(not [n for n in os.listdir(os.path.dirname(stored)) if n.endswith(".tmp")], "no temporary file is left")
    status, _, again = srv.json("POST", "/v1/files", data, {"Content-Type": "application/octet-stream"})
    check(status == 200 and again == up, "the same bytes again (application/octet-stream) -> 200, the same answer")

    status, _, got = srv.json("GET", f"/v1/files/{sha}")
    check(status == 200 and got == up, "GET /v1/files/<sha256> answers the upload")
    for other in ["0" * 64, sha.upper(), "..%2F..%2Fdisphd.db", sha + ".hdf5"]:
        status, _, p = srv.json("GET", f"/v1/files/{other}")
        check(status == 404 and p["type"] == "/problems/not-found", f"GET /v1/files/{other[:20]}... -> 404")
    status, _, job = srv.json("POST", "/v1/jobs", ic_spec(up["id"]))
    check(status == 201, f"a spec referencing the upload is accepted ({status})")
    job = srv.wait_state(job["id"], ("successful", "failed"))
    check(job["state"] == "successful", f"the job from the upload succeeds ({job['message']})")
    check(job["particles"]["fluid"] == N * N, f"it ran the file's {N * N} particles")
    status, _, lst = srv.json("GET", f"/v1/jobs/{job['id']}/snapshots")
    status, _, first = srv.request("GET", lst["snapshots"][0]["href"])
    with h5py.File(io.BytesIO(first)) as f:
        rho, T = f["PartType0/Density"][:], f["PartType0/Temperature"][:]
        spec_json = f["Parameters"].attrs["spec_json"]
    # The kernel sum of a square lattice at h = 1.3 dx is m/dV within the kernel's sampling bias (+1.05 %).
    check(np.all(np.abs(rho - 1.0) < 0.015), f"its density is summed from the lattice (rho = {rho.min():.4f})")
    check(np.allclose(T, T0, rtol=1e-12), "its temperature is u / c_V")
    check(b"upload:sha256:" + sha.encode() in (spec_json if isinstance(spec_json, bytes) else spec_json.encode())
          and srv.data.encode() not in (spec_json if isinstance(spec_json, bytes) else spec_json.encode()),
          "the snapshot's spec names the upload by its reference, not by a server path")

    # What the file holds is read when the job starts: an id the spec cannot map fails the job, its message names
    # the dataset and the id, and the upload by its reference, not by its server path.
    status, _, odd = srv.json("POST", "/v1/files", ic_bytes(material_id=401), HDF5)
    status, _, job = srv.json("POST", "/v1/jobs", ic_spec(odd["id"]))
    job = srv.wait_state(job["id"], ("successful", "failed"))
    check(job["state"] == "failed" and job["reason"] == "invalid-spec" and "material id 401" in job["message"]
          and odd["id"] + ":/PartType0/MaterialIDs" in job["message"] and srv.data not in job["message"],
          f"a file id the spec cannot map fails the job as invalid-spec, naming the upload ({job['message'][:120]})")
    status, _, v = srv.json("POST", "/v1/validate", ic_spec(up["id"]))
    check(status == 200 and v["scenario"]["initial_conditions"]["file"] == up["id"], "POST /v1/validate takes it too")
    check(srv.stop() == 0, "SIGTERM -> exit 0")


def refusals():
    cfg = write_config("refusals", {"limits": {"max_upload_bytes": 65536}})
    srv = Server(fresh("refusals"), "--config", cfg)
    big = ic_bytes(100)
    check(len(big) > 65536, f"a {len(big)}-byte file is over the 64 KiB limit")
    status, h, p = srv.json("POST", "/v1/files", big, HDF5)
    check(status == 413 and p["type"] == "/problems/payload-too-large" and p["limit"]["name"] == "max_upload_bytes"
          and p["limit"]["allowed"] == 65536 and h["content-type"] == "application/problem+json",
          "over max_upload_bytes -> 413 problem naming max_upload_bytes")
    conn = http.client.HTTPConnection("127.0.0.1", srv.port, timeout=30)   # no Content-Length: read up to the limit
    chunks = [big[i:i + 4096] for i in range(0, 70000, 4096)]
    conn.request("POST", "/v1/files", body=iter(chunks), headers={**HDF5, "Transfer-Encoding": "chunked"},
                 encode_chunked=True)
    r = conn.getresponse()
    p = json.loads(r.read())
    conn.close()
    check(r.status == 413 and p["limit"]["name"] == "max_upload_bytes", "a chunked upload passing the limit -> 413")
    status, _, p = srv.json("POST", "/v1/files", b"GIF89a" + b"\0" * 600, HDF5)
    check(status == 400 and p["type"] == "/problems/invalid-upload", "bytes without the HDF5 signature -> 400 invalid-upload")
    status, _, p = srv.json("POST", "/v1/files", ic_bytes(), {"Content-Type": "application/json"})
    check(status == 415 and p["type"] == "/problems/unsupported-media-type", "Content-Type application/json -> 415")
    status, _, p = srv.json("POST", "/v1/files", ic_bytes())
    check(status == 415, "no Content-Type -> 415")
    check(not os.path.exists(os.path.join(srv.data, "uploads")), "nothing refused was stored")
    small = ic_bytes(4)
    status, _, up = srv.json("POST", "/v1/files", small, HDF5)
    check(status == 201, f"a {len(small)}-byte file under the limit is stored")

    walled = ic_spec(up["id"])
    walled["boundaries"]["y"] = {"lower": {"type": "wall"}, "upper": {"type": "wall"}}
    walled["initial_conditions"]["wall_spacing"] = 1e-7
    status, _, p = srv.json("POST", "/v1/jobs", walled)
    check(status == 422 and p["type"] == "/problems/limit-exceeded" and p["errors"][0]["pointer"] == "/domain",
          "walls around the upload at a wall_spacing of 1e-7 m -> 422 limit-exceeded before anything is read")

    unknown = "upload:sha256:" + "0" * 64
    status, _, p = srv.json("POST", "/v1/jobs", ic_spec(unknown))
    check(status == 422 and p["type"] == "/problems/unknown-upload"
          and p["errors"][0]["pointer"] == "/initial_conditions/file", f"an unknown sha256 -> 422 unknown-upload")
    # Paths and look-alikes of a reference: every one is refused before anything is read.
    target = os.path.join(srv.data, "uploads", up["sha256"] + ".hdf5")
    for trick in [target, "/etc/passwd", "../uploads/" + up["sha256"] + ".hdf5", "file://" + target,
                  "upload:sha256:../" + up["sha256"], "upload:sha256:" + up["sha256"].upper(),
                  "upload:sha256:" + up["sha256"] + "/../../../etc/passwd", "upload:sha256:" + up["sha256"] + "\0",
                  "upload:sha256:" + up["sha256"][:63], " " + up["id"], "upload:sha1:" + up["sha256"][:40]]:
        for body in (ic_spec(trick), {**ic_spec(trick), "initial_conditions": trick}):
            status, _, p = srv.json("POST", "/v1/jobs", body)
            check(status == 422 and p["type"] == "/problems/invalid-scenario" and "POST /v1/files" in p["detail"],
                  f"initial_conditions {trick[:70]!r} -> 422")
    status, _, lst = srv.json("GET", "/v1/jobs")
    check(lst["jobs"] == [], "no job was queued")
    check(srv.stop() == 0, "SIGTERM -> exit 0")


run({"upload": upload, "refusals": refusals})
