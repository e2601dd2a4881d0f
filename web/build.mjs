// Builds the page into dist/: one bundle (three.js included, nothing fetched at run time) plus
// index.html and style.css. `npm run build`.
import { build } from 'esbuild';
import { cpSync, mkdirSync } from 'node:fs';

const here = new URL('.', import.meta.url).pathname;
mkdirSync(`${here}dist`, { recursive: true });
await build({
  entryPoints: [`${here}src/main.js`],
  bundle: true,
  minify: true,
  format: 'iife',
  target: 'es2020',
  outfile: `${here}dist/app.js`,
  logLevel: 'warning',
});
for (const f of ['index.html', 'style.css']) cpSync(`${here}${f}`, `${here}dist/${f}`);
