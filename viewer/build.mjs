// Bundles src/main.js with three.js into one self-contained script, dist/viewer.js, which
// strider inlines into plan.html (see src/viewer.rs of the root crate).
import { build } from 'esbuild';
import { readFileSync } from 'node:fs';

await build({
  entryPoints: ['src/main.js'],
  bundle: true,
  minify: true,
  format: 'iife',
  target: ['es2020'],
  outfile: 'dist/viewer.js',
  legalComments: 'eof',
  logLevel: 'info',
});
const out = readFileSync('dist/viewer.js', 'utf8');
if (/<\/script/i.test(out)) {
  console.error('dist/viewer.js contains "</script": it could not be inlined into plan.html');
  process.exit(1);
}
