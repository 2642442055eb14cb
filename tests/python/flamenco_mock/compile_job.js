// A small mock of Flamenco 3's job compiler runtime, enough to run a job type under Node.js:
//
//   node compile_job.js JOB_TYPE.js JOB.json [VARIABLES.json]
//
// Like the Manager it checks JOB_TYPE's settings, fills defaults, refuses a job missing a
// required setting, and runs compileJob(job) with the globals `author`, `path` and `print`.
// Prints {"label", "tasks": [{"name", "type", "dependencies", "commands": [{"name",
// "parameters", "argv"}]}]} as JSON; "argv" is what a Worker would run for a blender-render
// command once the Manager's variables (VARIABLES.json, e.g. {"blender": "/usr/bin/blender",
// "blenderArgs": "-b -y"}) are replaced. A compiler error is printed to stderr, exit status 1.
"use strict";
const fs = require("fs");
const nodePath = require("path");
const vm = require("vm");

const SETTING_TYPES = new Set(["string", "int32", "float", "bool"]);
const SUBTYPES = new Set(["file_path", "dir_path", "file_name", "hashed_file_path"]);

function fail(message) {
    process.stderr.write(String(message) + "\n");
    process.exit(1);
}

function checkJobType(jobType) {
    if (!jobType || typeof jobType.label !== "string" || !Array.isArray(jobType.settings)) {
        fail("JOB_TYPE should have a label and a settings list");
    }
    const keys = new Set();
    for (const s of jobType.settings) {
        if (typeof s.key !== "string" || !/^[a-z_][a-z0-9_]*$/.test(s.key)) {
            fail(`setting key ${JSON.stringify(s.key)} is not a lower-case identifier`);
        }
        if (keys.has(s.key)) fail(`setting ${s.key} is defined twice`);
        keys.add(s.key);
        if (!SETTING_TYPES.has(s.type)) fail(`setting ${s.key} has unknown type ${s.type}`);
        if (s.subtype !== undefined && !SUBTYPES.has(s.subtype)) {
            fail(`setting ${s.key} has unknown subtype ${s.subtype}`);
        }
        if (s.default !== undefined && typeof s.default !== (s.type === "string" ? "string" :
            s.type === "bool" ? "boolean" : "number")) {
            fail(`setting ${s.key}: default ${JSON.stringify(s.default)} is not a ${s.type}`);
        }
    }
}

// Flamenco's variable replacement: {name} by its value, unknown names left alone.
function expand(text, variables) {
    return String(text).replace(/{([^}]+)}/g, (m, name) =>
        Object.prototype.hasOwnProperty.call(variables, name) ? variables[name] : m);
}

// The Worker's blender-render: exe, exeArgs split on spaces, argsBefore, blendfile unless
// empty, args (flamenco/internal/worker/command_blender.go).
function blenderArgv(parameters, variables) {
    const exe = expand(parameters.exe, variables);
    if (!exe) fail("blender-render: missing 'exe' parameter");
    for (const key of ["argsBefore", "args"]) {
        const list = parameters[key];
        if (!Array.isArray(list) || !list.every((a) => typeof a === "string")) {
            fail(`blender-render: '${key}' should be a list of strings`);
        }
    }
    if (typeof parameters.blendfile !== "string") fail("blender-render: 'blendfile' not a string");
    const exeArgs = expand(parameters.exeArgs || "", variables).split(" ").filter((a) => a);
    const blendfile = parameters.blendfile ? [expand(parameters.blendfile, variables)] : [];
    return [exe].concat(exeArgs, parameters.argsBefore.map((a) => expand(a, variables)),
                        blendfile, parameters.args.map((a) => expand(a, variables)));
}

function main() {
    const [scriptPath, jobPath, variablesPath] = process.argv.slice(2);
    if (!scriptPath || !jobPath) {
        fail("usage: node compile_job.js JOB_TYPE.js JOB.json [VARIABLES.json]");
    }
    const variables = variablesPath ? JSON.parse(fs.readFileSync(variablesPath, "utf8")) : {};
    const tasks = [];
    const author = {
        Task(name, type) {
            if (typeof name !== "string" || !name) fail("author.Task needs a name");
            const task = {name, type, commands: [], dependencies: []};
            return {
                _task: task,
                addCommand(command) { task.commands.push(command); },
                addDependency(other) { task.dependencies.push(other._task.name); },
            };
        },
        Command(name, parameters) { return {name, parameters}; },
    };
    const path = {
        basename: (p) => nodePath.posix.basename(p),
        dirname: (p) => nodePath.posix.dirname(p),
        join: (...parts) => nodePath.posix.join(...parts),
    };
    const sandbox = {author, path, print: (...a) => process.stderr.write(a.join(" ") + "\n")};
    vm.createContext(sandbox);
    vm.runInContext(fs.readFileSync(scriptPath, "utf8") +
                    "\n;globalThis.JOB_TYPE = JOB_TYPE; globalThis.compileJob = compileJob;",
                    sandbox, {filename: scriptPath});
    checkJobType(sandbox.JOB_TYPE);

    const submitted = JSON.parse(fs.readFileSync(jobPath, "utf8"));
    const settings = Object.assign({}, submitted.settings);
    for (const s of sandbox.JOB_TYPE.settings) {
        if (settings[s.key] === undefined && s.default !== undefined) settings[s.key] = s.default;
        if (s.required && (settings[s.key] === undefined || settings[s.key] === "")) {
            fail(`job is missing the required setting ${s.key}`);
        }
    }
    const names = new Set();
    const job = {
        name: submitted.name || "job", created: new Date(0), settings,
        addTask(handle) {
            if (names.has(handle._task.name)) fail(`task name ${handle._task.name} used twice`);
            names.add(handle._task.name);
            tasks.push(handle._task);
        },
    };
    try {
        sandbox.compileJob(job);
    } catch (error) {
        fail(error instanceof Error ? error.message : error);
    }
    for (const task of tasks) {
        for (const command of task.commands) {
            if (command.name === "blender-render") {
                command.argv = blenderArgv(command.parameters, variables);
            }
        }
    }
    process.stdout.write(JSON.stringify({label: sandbox.JOB_TYPE.label, tasks}) + "\n");
}

main();
