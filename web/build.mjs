// Builds the page into dist/: one bundle (three.js included, nothing fetched at run time) plus
// index.html and style.css. `npm run build`.
import { build } from 'esbuild';
import { cpSync, mkdirSync, rmSync } from 'node:fs';

const here = new URL('.', import.meta.url).pathname;
rmSync(`${here}dist`, { recursive: true, force: true });
mkdirSync(`${here}dist`, { recursive: true });
await build({
  entryPoints: [`${here}src/main.js`],
  bundle: true,
  minify: true,
  format: 'esm',
  splitting: true, // three.js goes into its own chunk, loaded after the 2D view is drawn
  target: 'es2020',
  outdir: `${here}dist`,
  entryNames: '[name]',
  chunkNames: 'chunks/[name]-[hash]',
  logLevel: 'warning',
});
for (const f of ['index.html', 'style.css']) cpSync(`${here}${f}`, `${here}dist/${f}`);
