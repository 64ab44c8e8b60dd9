#!/usr/bin/env node
// gltf_validate.mjs FILE... — the Khronos glTF validator on each .glb or .gltf (a .gltf's .bin and
// other relative resources are read from beside it). Prints every message of each report and
// exits 1 when any file has an error or a warning (infos and hints are printed, not failures) or
// cannot be read or recognised, 2 when the validator package is missing or not the pinned version
// (scripts/setup installs it in build/tools/gltf-validator).
import { readFile } from "node:fs/promises";
import path from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";

const PINNED = "2.0.0-dev.3.10";
const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..", "..");
const packageDir = path.join(root, "build", "tools", "gltf-validator", "node_modules", "gltf-validator");
const SEVERITY = ["error", "warning", "info", "hint"];

async function loadValidator() {
    try {
        const meta = JSON.parse(await readFile(path.join(packageDir, "package.json"), "utf8"));
        if (meta.version !== PINNED) return { problem: `is version ${meta.version}, not ${PINNED}` };
        return { validator: await import(pathToFileURL(path.join(packageDir, "module.mjs")).href) };
    } catch (e) {
        return { problem: `is missing (${e.code ?? e.message})` };
    }
}

async function validate(validator, file) {
    const bytes = new Uint8Array(await readFile(file));
    const folder = path.dirname(path.resolve(file));
    const report = await validator.validateBytes(bytes, {
        uri: path.basename(file),
        maxIssues: 0,
        writeTimestamp: false,
        // Resources the asset names (a .gltf's .bin) are read from beside it, and only from there.
        externalResourceFunction: async (uri) => {
            const resource = path.resolve(folder, decodeURIComponent(uri));
            if (path.dirname(resource) !== folder) throw new Error(`${uri} is not beside ${file}`);
            return new Uint8Array(await readFile(resource));
        },
    });
    const issues = report.issues;
    console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
                `${issues.numInfos} infos, ${issues.numHints} hints` +
                ` (glTF validator ${report.validatorVersion})`);
    for (const m of issues.messages)
        console.log(`  ${SEVERITY[m.severity] ?? m.severity} ${m.code} at ${m.pointer ?? "(file)"}: ${m.message}`);
    return issues.numErrors + issues.numWarnings === 0;
}

const files = process.argv.slice(2);
if (files.length === 0) {
    console.error("usage: gltf_validate.mjs FILE.glb|FILE.gltf ...");
    process.exit(2);
}
const { validator, problem } = await loadValidator();
if (!validator) {
    console.error(`gltf_validate: the Khronos glTF validator (npm gltf-validator ${PINNED}) in ${packageDir} ` +
                  `${problem}: run scripts/setup`);
    process.exit(2);
}
let ok = true;
for (const file of files) {
    try {
        ok = (await validate(validator, file)) && ok;
    } catch (e) {
        console.log(`${file}: not validated: ${e.message ?? e}`);
        ok = false;
    }
}
process.exit(ok ? 0 : 1);
