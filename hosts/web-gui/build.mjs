// Bundles the GUI: src/main.js and everything it imports (three.js, urdf-loader) into one app.js, with index.html and
// app.css beside it. No CDN, no network at run time. Usage: node build.mjs SOURCE_DIR NODE_MODULES OUT_DIR
import { createRequire } from 'node:module';
import { copyFileSync } from 'node:fs';
import path from 'node:path';

const [source, modules, out] = process.argv.slice(2);
const esbuild = createRequire(path.join(modules, 'noop.js'))('esbuild');
await esbuild.build({
  entryPoints: [path.join(source, 'src', 'main.js')],
  bundle: true,
  format: 'esm',
  minify: true,
  target: 'es2020',
  nodePaths: [modules],
  outfile: path.join(out, 'app.js'),
  logLevel: 'warning',
  legalComments: 'eof',
});
for (const file of ['index.html', 'app.css']) copyFileSync(path.join(source, 'src', file), path.join(out, file));
