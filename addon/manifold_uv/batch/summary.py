"""DIR/batch.json, the summary of a batch: {"files", "succeeded", "failed": [{"file", "error"}],
"seconds"} from the job.run_file records, in the order of the input files. No bpy."""
import json
import os

SUMMARY = "batch.json"


def summary(records, seconds):
    """The batch.json object of `records` ({"file", "ok", "error", "seconds"} each)."""
    failed = [{"file": r["file"], "error": r["error"] or "failed without a message"}
              for r in records if not r["ok"]]
    return {"files": len(records), "succeeded": len(records) - len(failed), "failed": failed,
            "seconds": round(float(seconds), 3)}


def write_summary(records, out_dir, seconds):
    """Writes DIR/batch.json (sorted keys; under a temporary name, then renamed) and returns
    the object written."""
    document = summary(records, seconds)
    path = os.path.join(out_dir, SUMMARY)
    scratch = path + ".part"
    with open(scratch, "w", encoding="utf-8") as f:
        json.dump(document, f, indent=2, sort_keys=True)
        f.write("\n")
    os.replace(scratch, path)
    return document
