// Validates a .glb with the Khronos glTF-Validator (npm package
// gltf-validator); prints the report's counts and exits 1 on any error or warning.
//   node tools/gltf_validate.js FILE.glb
const fs = require("fs");
const validator = require("gltf-validator");

const file = process.argv[2];
const data = new Uint8Array(fs.readFileSync(file));
validator.validateBytes(data).then((report) => {
  const issues = report.issues;
  console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ${issues.numInfos} infos`);
  for (const m of issues.messages.filter((m) => m.severity === 0)) console.log(`  ${m.code}: ${m.message} (${m.pointer})`);
  process.exit(issues.numErrors > 0 || issues.numWarnings > 0 ? 1 : 0);
}, (error) => {
  console.error(`${file}: ${error}`);
  process.exit(2);
});
