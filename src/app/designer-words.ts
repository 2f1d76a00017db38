/**
 * A spec error in the designer's words (issue 12, item 5): the panel names its controls, not the
 * spec's JSON paths — "row 1 of the chart (line 2 as typed), stitch 2", "yarn b's fuzz width",
 * "guide bar 1's chain" for "chart.rows[1] (chart row 1 from the bottom), column 2",
 * "yarns[1].fuzzWidth", "bars[0].chain". The CLI and the page API keep the path (a script
 * fixes the JSON). Pure text in, text out.
 */

/** Words for a camelCase key: "samplesPerLoop" → "samples per loop". */
function keyWords(key: string): string {
  return key.replace(/([a-z])([A-Z])/g, '$1 $2').toLowerCase();
}

/** The designer's yarns are a, b, c … in order. */
const yarnLetter = (i: number): string => String.fromCharCode(97 + i);

const NAMED: Record<string, string> = {
  'weave.rows': 'the weave rows',
  weave: 'the weave',
  'warp.yarns': 'the warp order',
  'weft.yarns': 'the weft order',
  'warp.spacing': 'the warp spacing',
  'weft.spacing': 'the weft spacing',
  'weft.selvedge': 'the selvedge',
  'regions.key': 'the weaves of the regions',
  'regions.rows': 'the region rows',
  'blocks.key': "the blocks' key",
  'blocks.rows': 'the blocks',
  'render.view': 'the view',
  'render.lighting': 'the lighting',
  'render.background': 'the background',
};

/** One JSON path as the panel would say it. */
function pathWords(path: string): string {
  if (NAMED[path]) return NAMED[path];
  let m = /^yarns\[(\d+)\](?:\.(\w+))?$/.exec(path);
  if (m) return m[2] ? `yarn ${yarnLetter(Number(m[1]))}'s ${keyWords(m[2])}` : `yarn ${yarnLetter(Number(m[1]))}`;
  m = /^bars\[(\d+)\](?:\.(\w+))?$/.exec(path);
  if (m) return m[2] ? `guide bar ${Number(m[1]) + 1}'s ${keyWords(m[2])}` : `guide bar ${Number(m[1]) + 1}`;
  m = /^stripes\[(\d+)\]$/.exec(path);
  if (m) return `stripe ${Number(m[1]) + 1}`;
  m = /^(blocks|regions|weave)\.rows\[(\d+)\]$/.exec(path);
  if (m) return `line ${Number(m[2]) + 1} of the ${m[1] === 'weave' ? 'weave' : m[1]}`;
  m = /^(warp|weft)\.yarns\[(\d+)\]$/.exec(path);
  if (m) return `thread ${Number(m[2]) + 1} of the ${m[1]} order`;
  m = /^chart\.rows\[(\d+)\]$/.exec(path);
  if (m) return `line ${Number(m[1]) + 1} of the chart`;
  m = /^(?:loop|mesh|spline)\.(\w+)$/.exec(path);
  if (m) return `the ${path.startsWith('loop') ? 'loop ' : ''}${keyWords(m[1])}`;
  // anything else: its keys as words, indices counted from 1
  return path.replace(/\[(\d+)\]/g, (_s, i: string) => ` ${Number(i) + 1}`).split('.').map(keyWords).join(' ');
}

/** `message` (a spec error's one sentence) with its JSON paths in the panel's words. */
export function designerWords(message: string): string {
  // a chart row: knitters count rows from the bottom; the text is typed top row first
  let text = message.replace(/chart\.rows\[(\d+)\] \(chart row (\d+) from the bottom\)/g, (_s, i: string, row: string) => `row ${row} of the chart (line ${Number(i) + 1} as typed)`);
  const chart = text !== message || /^chart\b/.test(message);
  // paths: a name followed by .key or [index] parts (not "e.g.", not inside the user's quoted text)
  text = text
    .split(/("[^"]*")/)
    .map((part, i) => (i % 2 === 1 ? part : part.replace(/\b[a-z][A-Za-z]+(?:\.[a-z][A-Za-z]+|\[\d+\])+/g, (path) => pathWords(path))))
    .join('');
  // in a chart a column is a stitch
  if (chart) text = text.replace(/\bcolumns (\d+)–(\d+)/g, 'stitches $1–$2').replace(/\bcolumn (\d+)/g, 'stitch $1');
  return text.charAt(0).toUpperCase() + text.slice(1);
}
