/** Yarn names by position: the letter of yarn i (up to the spec's 16 yarns). */
export const YARN_LETTERS = 'abcdefghijklmnop';
