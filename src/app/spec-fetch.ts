/**
 * The embed's `src` parameter: the text of a spec file on the viewer's own site, at most
 * MAX_MESSAGE_CHARS long; a network failure, an HTTP error or an oversize file is one sentence.
 */
import { MAX_MESSAGE_CHARS } from './embed-messages';

export async function fetchSpecText(url: string): Promise<string> {
  let response: Response;
  try {
    response = await fetch(url, { credentials: 'same-origin' });
  } catch {
    throw new Error(`The spec file ${url} could not be fetched (the network or the server refused it).`);
  }
  if (!response.ok) throw new Error(`The spec file ${url} could not be loaded: the server answered ${response.status}${response.statusText ? ` ${response.statusText}` : ''}.`);
  // (a server that answers every address with its home page: a web page is not a spec)
  if (/text\/html/i.test(response.headers.get('content-type') ?? '')) throw new Error(`The spec file ${url} is a web page (text/html), not a spec; check the address.`);
  const declared = Number(response.headers.get('content-length'));
  const tooLong = (n: number) => new Error(`The spec file ${url} is ${n.toLocaleString('en-US')} bytes, over the ${MAX_MESSAGE_CHARS.toLocaleString('en-US')} a spec may have.`);
  if (declared > MAX_MESSAGE_CHARS) throw tooLong(declared);
  const text = await response.text();
  if (text.length > MAX_MESSAGE_CHARS) throw tooLong(text.length);
  return text;
}
