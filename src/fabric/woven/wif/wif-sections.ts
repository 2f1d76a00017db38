import { oneLineMessage, quoteUserText } from '../../../math/user-text';

/**
 * The text layer of a WIF file (Weaving Information File, version 1.1): `[SECTION]` headers and
 * `key=value` lines, each remembered with its line number for messages. As the standard asks:
 * section and key names are case-insensitive; `;` starts a comment line; blank lines are
 * ignored; CR LF or LF; sections in any order. Forgiving where weaving programs are sloppy —
 * lines before the first section, a line without "=" and a repeated key are warnings (the first
 * value of a key is kept), never errors.
 */
export interface WifEntry {
  key: string;
  value: string;
  line: number;
}

export interface WifSection {
  name: string;
  line: number;
  entries: Map<string, WifEntry>;
}

export interface WifText {
  sections: Map<string, WifSection>;
  warnings: string[];
}

/** A WIF problem a user must fix: one sentence naming the section and line. */
export class WifError extends Error {
  constructor(message: string) {
    super(oneLineMessage(message));
    this.name = 'WifError';
  }
}

/** The largest WIF text read (a 2,000-end draft with every section is well under 1 MB). */
export const MAX_WIF_BYTES = 16 * 1024 * 1024;

export function readWifText(text: string): WifText {
  if (text.length > MAX_WIF_BYTES) throw new WifError(`the WIF file is ${text.length.toLocaleString('en-US')} characters long, over the ${MAX_WIF_BYTES.toLocaleString('en-US')} a draft may have.`);
  const sections = new Map<string, WifSection>();
  const warnings: string[] = [];
  let current: WifSection | null = null;
  const lines = text.replace(/^\uFEFF/, '').split(/\r\n|\r|\n/);
  lines.forEach((raw, i) => {
    const line = i + 1;
    const t = raw.trim();
    if (t === '' || t.startsWith(';')) return;
    const header = /^\[([^\]]*)\]$/.exec(t);
    if (header) {
      const name = header[1].trim().toUpperCase();
      if (sections.has(name)) {
        warnings.push(`line ${line}: section [${name}] appears again (first at line ${sections.get(name)!.line}); its entries are added to the first.`);
        current = sections.get(name)!;
      } else {
        current = { name, line, entries: new Map() };
        sections.set(name, current);
      }
      return;
    }
    if (current === null) {
      warnings.push(`line ${line}: text before the first section is ignored (${quoteUserText(t, 24)}).`);
      return;
    }
    const eq = t.indexOf('=');
    if (eq < 0) {
      warnings.push(`[${current.name}] line ${line}: ${quoteUserText(t, 24)} has no "=" and is ignored.`);
      return;
    }
    const key = t.slice(0, eq).trim().toUpperCase();
    const value = t.slice(eq + 1).trim();
    if (current.entries.has(key)) {
      warnings.push(`[${current.name}] line ${line}: ${quoteUserText(key, 24)} is given again (first at line ${current.entries.get(key)!.line}); the first value is kept.`);
      return;
    }
    current.entries.set(key, { key, value, line });
  });
  return { sections, warnings };
}
