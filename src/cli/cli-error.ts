/** Bad input the user can fix: printed as one `error:` line, exit code 2 (DESIGN.md "CLI"). */
export class UsageError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'UsageError';
  }
}
