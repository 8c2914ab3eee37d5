// The body of scripts/validate-gltf: runs gltf-validator's validateBytes on each file.
import { createRequire } from 'node:module';
import { readFileSync, readdirSync, statSync } from 'node:fs';
import path from 'node:path';

const require = createRequire(import.meta.url);
const validator = require('../node_modules/gltf-validator');

const SEVERITY = ['error', 'warning', 'info', 'hint'];

function expand(args) {
  const files = [];
  for (const arg of args) {
    if (statSync(arg, { throwIfNoEntry: false })?.isDirectory()) {
      const found = readdirSync(arg).filter((f) => /\.(glb|gltf)$/i.test(f)).sort();
      if (found.length === 0) throw new Error(`no .glb or .gltf files in '${arg}'`);
      files.push(...found.map((f) => path.join(arg, f)));
    } else {
      files.push(arg);
    }
  }
  return files;
}

async function validate(file) {
  const bytes = new Uint8Array(readFileSync(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0, // all of them
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        try {
          resolve(new Uint8Array(readFileSync(path.resolve(path.dirname(file), decodeURIComponent(uri)))));
        } catch (e) {
          reject(e.toString());
        }
      }),
  });
  const { numErrors, numWarnings, numInfos, numHints, messages } = report.issues;
  console.log(`${file}: ${numErrors} errors, ${numWarnings} warnings, ${numInfos} infos, ${numHints} hints`);
  for (const m of messages) {
    console.log(`  ${SEVERITY[m.severity] ?? m.severity} ${m.code}${m.pointer ? ' at ' + m.pointer : ''}: ${m.message}`);
  }
  return numErrors === 0 && numWarnings === 0;
}

const args = process.argv.slice(2);
if (args.length === 0) {
  console.error('usage: validate-gltf FILE_OR_DIR...');
  process.exit(2);
}
let files;
try {
  files = expand(args);
} catch (e) {
  console.error(`validate-gltf: ${e.message}`);
  process.exit(2);
}
let ok = true;
for (const file of files) {
  try {
    ok = (await validate(file)) && ok;
  } catch (e) {
    console.error(`validate-gltf: cannot validate '${file}': ${e.message ?? e}`);
    process.exit(2);
  }
}
process.exit(ok ? 0 : 1);
