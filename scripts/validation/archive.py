"""Run archives: a plan's finished runs packed into one tar.xz, and unpacked again.

The coarse suite takes about 9 h of one core; a session here has 3 h and starts on a
fresh machine. `scripts/validate --archive FILE` packs the finished runs of the plan
(their text outputs, and their particle fields where those are small) so they can be
committed; `scripts/validate --restore FILE` puts them back into the run directories,
where the runner reuses them as it reuses any finished run (same spec, status ok). The
report's version check is unchanged: runs of a version whose solver differs from the
tree's are refused when the report is drawn (report.same_solver).

Left out of an archive: checkpoint/ (large, and a finished run needs none), the runs
that did not finish, and runs whose fields/ exceed the limit (those are rerun).

Runs outside the plan's directory that the report reads (the 2 h headline run of
bench/coupled_headline.py, in out/headline/) travel as "extra" runs: packed under their
key with their place in the tree in the manifest, restored to that place only. The report
reads no fields of them, so their fields/ are left out when over the limit instead of the
run being left out.
"""

import io
import json
import os
import shutil
import tarfile

from .runner import _load, finished

FIELD_LIMIT = 20 * 2 ** 20  # bytes of fields/ a run may bring into an archive
MANIFEST = "MANIFEST.json"


def _size(directory):
    total = 0
    for root, _dirs, files in os.walk(directory):
        total += sum(os.path.getsize(os.path.join(root, f)) for f in files)
    return total


def _add_run(tar, key, directory, skip_fields):
    """Add the files of one run directory under `key`/ (no checkpoint/, and no fields/ if
    `skip_fields`)."""
    for root, dirs, files in os.walk(directory):
        dirs[:] = sorted(d for d in dirs if not (root == directory and (
            d == "checkpoint" or (skip_fields and d == "fields"))))
        for name in sorted(files):
            full = os.path.join(root, name)
            tar.add(full, arcname=os.path.join(key, os.path.relpath(full, directory)), recursive=False)


def pack(runs, out_root, path, field_limit=FIELD_LIMIT, extra=None):
    """Pack the finished runs among `runs` (plan.Run) from `out_root` into `path` (tar.xz),
    and the finished ones of `extra` ({key: (directory, place)}: a run outside the plan's
    directory, `place` its path relative to the tree, see the module's text). Returns
    (packed keys, [(key, why left out)]). Refuses (FileExistsError) to overwrite `path`: an
    archive is a record."""
    if os.path.exists(path):
        raise FileExistsError("%s exists; an archive is not overwritten (remove it first)" % path)
    packed, left, manifest = [], [], {}
    todo = [(run.key, os.path.join(out_root, run.key), None) for run in runs]
    todo += [(key, directory, place) for key, (directory, place) in sorted((extra or {}).items())]
    tmp = path + ".part"
    with tarfile.open(tmp, "w:xz") as tar:
        for key, directory, place in todo:
            record = finished(directory)
            if record is None:
                if os.path.isdir(directory):
                    left.append((key, "not finished"))
                continue
            fields = os.path.join(directory, "fields")
            size = _size(fields) if os.path.isdir(fields) else 0
            big = size > field_limit
            if big and place is None:
                left.append((key, "fields/ is %.0f MiB (limit %.0f MiB): rerun it" % (
                    size / 2 ** 20, field_limit / 2 ** 20)))
                continue
            _add_run(tar, key, directory, big)
            summary = _load(os.path.join(directory, "summary.json")) or {}
            manifest[key] = {"version": summary.get("version"), "spec": record.get("spec")}
            if place is not None:
                manifest[key]["place"] = place
            packed.append(key)
            if big:
                left.append((key, "packed without its fields/ (%.0f MiB; the report reads none)" % (
                    size / 2 ** 20)))
        data = json.dumps(manifest, indent=1, sort_keys=True).encode("utf-8")
        info = tarfile.TarInfo(MANIFEST)
        info.size = len(data)
        tar.addfile(info, io.BytesIO(data))
    os.replace(tmp, path)
    return packed, left


def unpack(path, out_root, keys, force=False, extra=None):
    """Restore the runs of archive `path` whose keys are in `keys` (the plan's) into
    `out_root`, and those of `extra` ({key: (directory, place)}, as for pack) into their
    directory, if the archive's place for them is the same. A run directory already there
    (a finished run, or one still running or stopped with its checkpoint) is kept unless
    `force`. Each run is unpacked beside its directory and moved into place whole.
    Returns (restored keys, [(key, why not)]). Members outside a run directory of the
    archive's manifest, and a malformed manifest, are refused (ValueError)."""
    restored, kept = [], []
    with tarfile.open(path, "r:xz") as tar:
        member = tar.getmember(MANIFEST)
        manifest = json.load(tar.extractfile(member))
        if not isinstance(manifest, dict) or not all(isinstance(v, dict) for v in manifest.values()):
            raise ValueError("%s: malformed %s" % (path, MANIFEST))
        members = {}
        for m in tar.getmembers():
            if m.name == MANIFEST:
                continue
            parts = [p for p in m.name.split("/") if p not in ("", ".")]
            if (os.path.isabs(m.name) or ".." in parts or not parts or parts[0] not in manifest
                    or not (m.isfile() or m.isdir()) or (m.isfile() and len(parts) < 2)):
                raise ValueError("%s: refusing member %r" % (path, m.name))
            if m.isfile():
                members.setdefault(parts[0], []).append((m, "/".join(parts[1:])))
        extra = extra or {}
        for key in sorted(manifest):
            place = manifest[key].get("place")
            if place is not None:
                if key not in extra or extra[key][1] != place:
                    kept.append((key, "not restored: its place %s is not read with these options "
                                      "(the headline travels without --out)" % place))
                    continue
                directory = extra[key][0]
            elif key in keys:
                directory = os.path.join(out_root, key)
            else:
                kept.append((key, "not a run of this plan"))
                continue
            if not force and os.path.isdir(directory) and os.listdir(directory):
                kept.append((key, "a %s run is already there (--force replaces it)" % (
                    "finished" if finished(directory) else "running or unfinished")))
                continue
            part = directory.rstrip("/") + ".part"
            if os.path.isdir(part):
                shutil.rmtree(part)
            os.makedirs(part)
            for m, name in members.get(key, []):
                m.name = name
                tar.extract(m, part, set_attrs=False)
            if os.path.isdir(directory):
                shutil.rmtree(directory)
            os.replace(part, directory)
            restored.append(key)
    return restored, kept
