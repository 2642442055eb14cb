// Flamenco 3 job type "Manifold UV Batch": one task per input file, each one `blender-render`
// command running the batch script (manifold_uv/batch/blender_job.py) on that file, exactly the
// Blender run of job.run_file, so the outputs DIR/<stem>.{blend,glb,png,json} are a serial
// batch's.
//
// Install: copy this file into the Manager's `scripts/` folder (next to flamenco-manager) and
// restart it. Every Worker needs the add-on folder (for `batch_script`) and the output folder
// under the paths given, and the `blender` task type. Flamenco re-queues the task of a Worker
// that is lost, and retries a failed task up to its own limit before failing it.
//
// Needs a Worker that accepts an empty `blendfile` (the batch script builds the scene itself:
// the Worker then passes no file to Blender).

const JOB_TYPE = {
    label: "Manifold UV Batch",
    description: "Parameterize, bake, export and preview every input mesh with manifold_uv",
    settings: [
        {key: "files", type: "string", required: true, visible: "submission",
         description: "Input meshes (OBJ, OFF, PLY, glTF, .blend), one absolute path per line"},
        {key: "out_dir", type: "string", subtype: "dir_path", required: true,
         description: "Output folder receiving <stem>.blend, .glb, .json and .png"},
        {key: "batch_script", type: "string", subtype: "file_path", required: true,
         description: "manifold_uv/batch/blender_job.py of the add-on, as the Workers see it"},
        {key: "texture_size", type: "int32", default: 0, visible: "submission",
         description: "Pixels per side of the baked atlas; 0 for the add-on's default"},
        {key: "render_size", type: "int32", default: 0, visible: "submission",
         description: "Pixels per side of the preview render; 0 for the batch's default"},
    ]
};

// The input types job.run_file accepts (job.SUPPORTED).
const SUPPORTED = [".obj", ".off", ".ply", ".gltf", ".glb", ".blend"];
// Renamed into place in job.run_file's order; the JSON report last marks a complete set.
const OUTPUTS = [".blend", ".glb", ".png", ".json"];

function compileJob(job) {
    const settings = job.settings;
    const files = inputFiles(settings.files);
    if (!settings.out_dir) throw "manifold_uv batch: the out_dir setting is empty";
    if (!settings.batch_script) throw "manifold_uv batch: the batch_script setting is empty";
    for (const key of ["texture_size", "render_size"]) {
        const value = settings[key];
        if (value !== undefined && (!Number.isInteger(value) || value < 0)) {
            throw `manifold_uv batch: ${key} should be a whole number of pixels (0 for the ` +
                `default), got ${value}`;
        }
    }
    const stems = {};
    for (const file of files) {
        const name = stem(file);
        if (stems[name] !== undefined) {
            throw `manifold_uv batch: input files ${stems[name]} and ${file} would both write ` +
                `${name}.* in the output folder: rename one of them`;
        }
        stems[name] = file;
        const task = author.Task(`manifold_uv-${name}`, "blender");
        task.addCommand(fileCommand(settings, file, name));
        job.addTask(task);
    }
}

// The input paths of the `files` setting: one a line, blank lines and surrounding spaces aside.
function inputFiles(text) {
    const files = String(text || "").split(/\r?\n/).map((line) => line.trim())
        .filter((line) => line.length > 0);
    if (files.length === 0) throw "manifold_uv batch: the files setting lists no input file";
    for (const file of files) {
        const ext = extension(file).toLowerCase();
        if (!SUPPORTED.includes(ext)) {
            throw `manifold_uv batch: ${file}: unsupported file type '${ext}' (expected one of ` +
                `${SUPPORTED.join(", ")})`;
        }
    }
    return files;
}

// Python's os.path.splitext on the base name: leading dots belong to the stem.
function splitBase(file) {
    const base = path.basename(file);
    let start = 0;
    while (start < base.length && base[start] === ".") start++;
    const dot = base.lastIndexOf(".");
    return dot > start ? [base.slice(0, dot), base.slice(dot)] : [base, ""];
}

function stem(file) {
    return splitBase(file)[0];
}

function extension(file) {
    return splitBase(file)[1];
}

// The Blender run of one file: a fresh scratch folder, the batch script writing into it, then
// the outputs renamed into the output folder (same file system, so each rename is atomic).
// --python-exit-code 1 stops Blender at the first failing step, so a failed file moves nothing.
function fileCommand(settings, file, name) {
    const scratch = path.join(settings.out_dir, `.${name}.muv-flamenco`);
    const quoted = (text) => JSON.stringify(text);  // a JSON string is a Python string literal
    const prepare = `import os, shutil; shutil.rmtree(${quoted(scratch)}, ignore_errors=True); ` +
        `os.makedirs(${quoted(scratch)})`;
    const finish = `import os, shutil; ` +
        `[os.replace(os.path.join(${quoted(scratch)}, ${quoted(name)} + e), ` +
        `os.path.join(${quoted(settings.out_dir)}, ${quoted(name)} + e)) ` +
        `for e in ${JSON.stringify(OUTPUTS)}]; shutil.rmtree(${quoted(scratch)})`;
    const scriptArgs = ["--input", file, "--out", scratch, "--stem", name];
    if (settings.texture_size) scriptArgs.push("--texture-size", String(settings.texture_size));
    if (settings.render_size) scriptArgs.push("--render-size", String(settings.render_size));
    return author.Command("blender-render", {
        exe: "{blender}",
        exeArgs: "{blenderArgs}",
        argsBefore: ["-b", "--factory-startup", "--python-exit-code", "1"],
        blendfile: "",
        args: ["--python-expr", prepare, "--python", settings.batch_script,
               "--python-expr", finish, "--"].concat(scriptArgs),
    });
}
