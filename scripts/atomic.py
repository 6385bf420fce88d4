"""One home for how the scripts write what they produce: atomically (a
temporary file beside the destination, then a rename), so that a script
stopped half-way leaves the old fixture, never half of a new one."""
import json
import os
import tempfile


def write_text(path, text):
    """Write `text` to `path` atomically."""
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=".tmp-", suffix=os.path.basename(path))
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise


def write_json(path, obj):
    """Write `obj` as indented JSON with a final newline, atomically."""
    write_text(path, json.dumps(obj, indent=1) + "\n")
