// Validates glTF/GLB files with the Khronos glTF Validator (npm gltf-validator,
// installed into the project's node_modules by scripts/deps.sh).
// Usage: node tests/gltf/validate.js FILE... ; prints "FILE: N errors, M warnings"
// per file and exits 1 if any file has errors (or cannot be validated).
const fs = require('fs');
const path = require('path');
let validator;
try {
  validator = require(path.join(__dirname, '..', '..', 'node_modules', 'gltf-validator'));
} catch (e) {
  console.error('validate.js: gltf-validator is not installed: run make deps (scripts/deps.sh)');
  process.exit(2);
}
(async () => {
  let bad = 0;
  for (const file of process.argv.slice(2)) {
    try {
      const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
        uri: path.basename(file),
        externalResourceFunction: (uri) =>
          new Promise((ok, fail) => fs.readFile(path.join(path.dirname(file), decodeURIComponent(uri)),
                                                (err, data) => (err ? fail(err.toString()) : ok(new Uint8Array(data))))),
      });
      const i = report.issues;
      console.log(`${path.basename(file)}: ${i.numErrors} errors, ${i.numWarnings} warnings`);
      if (i.numErrors > 0) {
        bad++;
        for (const m of i.messages.filter((m) => m.severity === 0).slice(0, 10))
          console.error(`  ${m.code} ${m.pointer || ''}: ${m.message}`);
      }
    } catch (e) {
      console.error(`${file}: cannot validate: ${e}`);
      bad++;
    }
  }
  process.exit(bad ? 1 : 0);
})();
