#!/usr/bin/env node
// `npm run test:mutations [-- <name filter>]`: proves the suite can fail. Each check first runs
// unmutated and must pass (else a failure would prove nothing). Each mutation below
// breaks one thing the tests claim to guard (a golden deleted, the yarn's brightness or hue, the
// shadows, the fuzz, the period code, Eq. 3, the --set rules), runs the tests that should notice,
// and restores the source. A mutation the tests do not catch is reported as MISSED and the
// script exits 1. Not part of `npm test` (it runs the browser suite several times, ~15 min);
// tests/README.md has the table of its last run.
import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync, renameSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const FIGURES = 'npx vite build --logLevel error && npx playwright test tests/e2e/figures.spec.ts';
const shaderLine = (glsl) =>
  `  addShaderPatch(material, 'mutation', (shader) => { shader.fragmentShader = shader.fragmentShader.replace('#include <colorspace_fragment>', '#include <colorspace_fragment>\\n${glsl}'); });\n  material.name = \`yarn:`;

/** { name, file, find, replace } edits a source file; { name, remove } moves a file away. */
const MUTATIONS = [
  { name: 'golden deleted (fig9d-vsm.png)', remove: 'tests/e2e/goldens/fig9d-vsm.png', check: FIGURES },
  { name: 'yarn brightness ×0.9 (fragment output)', file: 'src/render/yarn-material.ts', find: '  material.name = `yarn:', replace: shaderLine('gl_FragColor.rgb *= 0.9;'), check: FIGURES },
  { name: 'yarn brightness ×1.1 (fragment output)', file: 'src/render/yarn-material.ts', find: '  material.name = `yarn:', replace: shaderLine('gl_FragColor.rgb *= 1.1;'), check: FIGURES },
  { name: 'yarn hue shift R+20 B−20 (of 255)', file: 'src/render/yarn-material.ts', find: '  material.name = `yarn:', replace: shaderLine('gl_FragColor.rgb += vec3(20.0, 0.0, -20.0) / 255.0;'), check: FIGURES },
  // (the key light, not the meshes: three.js draws every shadow *receiver* into a VSM map too,
  // so mesh.castShadow = false changes nothing under VSM — a no-op mutation, tried and dropped)
  { name: 'shadows off (the key light casts none)', file: 'src/render/lights.ts', find: "key.castShadow = preset === 'vsm';", replace: 'key.castShadow = false;', check: FIGURES },
  { name: 'fuzz layer off (alpha cut at 0.95)', file: 'src/render/yarn-material.ts', find: 'alphaTest: options.alphaTest,', replace: 'alphaTest: 0.95,', all: true, check: FIGURES },
  {
    name: 'period ignores the cable-cross layer',
    file: 'src/fabric/weft-knit/knit-period.ts',
    find: '    { width: chart.width, height: chart.height, cells: crosses },\n',
    replace: '',
    check: 'npx vitest run tests/unit/fabric/minimal-period.test.ts tests/unit/fabric/minimal-period-property.test.ts',
  },
  {
    name: 'period ignores the yarn layer',
    file: 'src/fabric/weft-knit/knit-period.ts',
    find: '    { width: yarns.width, height: yarns.height, cells: yarns.cells },\n',
    replace: '',
    check: 'npx vitest run tests/unit/fabric/minimal-period-property.test.ts',
  },
  {
    name: 'Eq. 3 without its fuzz term (C = 0 on the edge rows)',
    file: 'src/image/core-diameter.ts',
    find: 'const ck = Math.min(0.98 * level, C + slope * Math.abs(g - row));',
    replace: 'const ck = 0;',
    check: 'npx vitest run tests/unit/image/photo-parts.test.ts',
  },
  {
    name: 'core diameter without the fuzz gradient',
    file: 'src/image/core-diameter.ts',
    find: 'const slope = Math.max(0, (p[g] - p[g2]) / 2);',
    replace: 'const slope = 0;',
    check: 'npx vitest run tests/unit/image/photo-parts.test.ts',
  },
  {
    name: '--set allows gaps in arrays',
    file: 'src/fabric/spec-override.ts',
    find: 'if (segment > node.length) {',
    replace: 'if (segment > node.length && false) {',
    check: 'npx vitest run tests/unit/cli/bad-input-regressions.test.ts -t gap',
  },
  {
    name: '--set walks the prototype chain (no own-property check, no forbidden names)',
    file: 'src/fabric/spec-override.ts',
    find: 'next = Object.hasOwn(container, segment) ? container[segment] : undefined;',
    replace: 'next = container[segment];',
    also: { find: "if (typeof s === 'string' && FORBIDDEN.has(s)) throw", replace: 'if (false) throw' },
    check: 'npx vitest run tests/unit/fuzz/spec-fuzz.test.ts tests/unit/cli/bad-input-regressions.test.ts',
  },
  {
    name: 'warp knit: no contact relaxation',
    file: 'src/fabric/contact-relaxation.ts',
    find: 'iterations: 100,',
    replace: 'iterations: 0,',
    check: 'npx vitest run tests/unit/fabric/warp-knit/warp-clearance.test.ts',
  },
  {
    name: 'woven: Eq. 1 always starts a row at Qm',
    file: 'src/fabric/woven/segment-filling.ts',
    find: "return (xP - xQm) ** 2 - (xP - xQn) ** 2 <= 0 ? 'Qm' : 'Qn';",
    replace: "return 'Qm';",
    check: 'npx vitest run tests/unit/fabric/woven/segment-filling.test.ts',
  },
  {
    name: 'woven: straight warps (the paper\'s shortcoming)',
    file: 'src/fabric/woven/woven-geometry.ts',
    find: 'export const WARP_CRIMP = 0.4;',
    replace: 'export const WARP_CRIMP = 0;',
    check: 'npx vitest run tests/unit/fabric/woven/woven-geometry.test.ts tests/unit/fabric/woven/woven-clearance.test.ts',
  },
  {
    name: 'woven: every float at the cloth (no float levels)',
    file: 'src/fabric/woven/float-levels.ts',
    find: '    for (let k = f.from + 1; k < f.to; k++) keys[k].z = -(1 + level[i]);',
    replace: '    for (let k = f.from + 1; k < f.to; k++) keys[k].z = -1;',
    check: 'npx vitest run tests/unit/fabric/woven/float-layout.test.ts tests/unit/fabric/woven/woven-clearance.test.ts',
  },
  {
    name: 'woven: no contact relaxation of a pattern\'s wefts',
    file: 'src/fabric/woven/float-relaxation.ts',
    find: '  const n = samples.weft.length;\n  if (n === 0) return;',
    replace: '  const n = samples.weft.length;\n  if (n >= 0) return;',
    check: 'npx vitest run tests/unit/fabric/woven/woven-clearance.test.ts',
  },
];

const filter = process.argv.slice(2).filter((a) => a !== '--').join(' ');
const selected = MUTATIONS.filter((m) => !filter || m.name.includes(filter));
const results = [];
const BACKUP = '.mutation-backup';

// A run killed mid-mutation (spawnSync blocks signal handlers) leaves a backup beside the file: put it back first.
for (const m of MUTATIONS) {
  const path = join(root, m.remove ?? m.file);
  if (existsSync(path + BACKUP)) {
    renameSync(path + BACKUP, path);
    process.stderr.write(`restored ${m.remove ?? m.file} from an interrupted run\n`);
  }
}

function run(check) {
  const r = spawnSync('bash', ['-c', check], { cwd: root, encoding: 'utf8', env: { ...process.env, CI: '1' }, maxBuffer: 256 * 1024 * 1024 });
  if (r.signal || r.status === null) {
    process.stderr.write(`aborted (${r.signal ?? 'no exit status'}) while running: ${check}\n`);
    return null;
  }
  return r;
}

function replaceOnce(text, find, replace, all, file) {
  if (!text.includes(find)) throw new Error(`mutation out of date: "${find}" is not in ${file}`);
  return all ? text.split(find).join(replace) : text.replace(find, replace);
}

// Every check must pass unmutated, or a failure would prove nothing about the mutation.
for (const check of new Set(selected.map((m) => m.check))) {
  process.stderr.write(`\n=== baseline: ${check}\n`);
  const r = run(check);
  if (!r) process.exit(130);
  if (r.status !== 0) {
    process.stderr.write(`${r.stdout}\n${r.stderr}\nerror: the check fails without any mutation; fix that first: ${check}\n`);
    process.exit(1);
  }
}

for (const m of selected) {
  const path = join(root, m.remove ?? m.file);
  if (!existsSync(path)) throw new Error(`mutation out of date: ${m.remove ?? m.file} does not exist`);
  let restore;
  if (m.remove) {
    renameSync(path, path + BACKUP);
    restore = () => renameSync(path + BACKUP, path);
  } else {
    const original = readFileSync(path, 'utf8');
    let text = replaceOnce(original, m.find, m.replace, m.all, m.file);
    if (m.also) text = replaceOnce(text, m.also.find, m.also.replace, false, m.file);
    writeFileSync(path + BACKUP, original);
    writeFileSync(path, text);
    restore = () => renameSync(path + BACKUP, path);
  }
  process.stderr.write(`\n=== ${m.name}: ${m.check}\n`);
  let r;
  try {
    r = run(m.check);
  } finally {
    restore();
  }
  if (!r) process.exit(130);
  const output = `${r.stdout}\n${r.stderr}`;
  // eslint-disable-next-line no-control-regex -- stripping terminal colour codes
  const lines = output.split('\n').map((l) => l.replace(/\x1b\[[0-9;]*m/g, '').trim());
  const failure = (lines.find((l) => /^(×|✘)/.test(l)) ?? lines.find((l) => /AssertionError|Counterexample|Error:/.test(l)) ?? '').slice(0, 160);
  const caught = r.status !== 0;
  results.push({ name: m.name, check: m.check.replace(/^.*&& /, ''), caught, failure });
  process.stderr.write(`${caught ? 'caught' : 'MISSED'} (exit ${r.status}) ${failure}\n`);
}

// the last browser check built dist/ from mutated source: build it again from the real one
if (selected.some((m) => m.check === FIGURES)) spawnSync('npx', ['vite', 'build', '--logLevel', 'error'], { cwd: root, stdio: 'inherit' });

process.stdout.write('\n| mutation | checked by | result | first failure |\n|---|---|---|---|\n');
for (const r of results) process.stdout.write(`| ${r.name} | \`${r.check}\` | ${r.caught ? 'caught' : '**MISSED**'} | ${r.failure.replace(/\|/g, '\\|')} |\n`);
process.exit(results.every((r) => r.caught) ? 0 : 1);
