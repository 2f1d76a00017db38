/**
 * The designer's project row (issue 13 item 6): Undo and Redo of design edits (also Ctrl+Z,
 * Ctrl+Shift+Z and Ctrl+Y outside text fields), Save project (one file: project-file.ts) and Open
 * project; autosave of every design shown (autosave.ts) and its restore when the page opens.
 */
import type { FabricSpec } from '../fabric/spec-types';
import { appearanceById, isKnownAppearance, registerAppearance } from '../image/appearance-registry';
import type { YarnAppearance } from '../yarn/appearance';
import { Autosave, readAutosave } from './autosave';
import { download } from './download';
import { EditHistory } from './edit-history';
import { isSuperseded, type FabricController } from './fabric-controller';
import { isReproducible, projectDocument, readProject } from './project-file';
import { userMessage } from './page-state';

/** The photo appearances a spec uses (the ones a link or the registry of another session cannot make again). */
export function photoAppearancesOf(spec: FabricSpec): YarnAppearance[] {
  return [...new Set(spec.yarns.map((y) => y.appearance))].filter((id) => !isReproducible(id) && isKnownAppearance(id)).map(appearanceById);
}

export class ProjectControls {
  private readonly history = new EditHistory<FabricSpec>((s) => JSON.stringify(s));
  readonly autosave = new Autosave();
  private readonly undoButton: HTMLButtonElement;
  private readonly redoButton: HTMLButtonElement;
  /**
   * Edits end where a panel control is let go (its `change` event): `generation` counts them, and
   * an input belongs to the edit it happened in. A live design is a frame of the edit of the
   * latest input; it merges with the design shown before it only if that was a frame of the same
   * edit. (Tied to the inputs, not to when a build finishes: a build started before a `change`
   * and shown after it is still its edit's frame, and the next edit is still a new step.)
   */
  private generation = 0;
  private inputGeneration = 0;
  /** the edit of the live design shown last; −1 after a design not from a panel edit. */
  private shownGeneration = -1;

  constructor(
    private readonly controller: FabricController,
    private readonly row: HTMLElement,
    /** the panel's controls (their `change` events end an edit: a slider let go, a field left). */
    controls: HTMLElement,
    /** shows a sentence under the row (null clears it). */
    private readonly say: (message: string | null) => void,
  ) {
    controls.addEventListener('input', () => (this.inputGeneration = this.generation), true);
    controls.addEventListener(
      'change',
      () => {
        this.inputGeneration = this.generation++;
      },
      true,
    );
    this.undoButton = row.querySelector('#undo') as HTMLButtonElement;
    this.redoButton = row.querySelector('#redo') as HTMLButtonElement;
    this.undoButton.addEventListener('click', () => this.step(-1));
    this.redoButton.addEventListener('click', () => this.step(1));
    window.addEventListener('keydown', (e) => {
      if (!(e.ctrlKey || e.metaKey) || e.altKey) return;
      const target = e.target as HTMLElement | null;
      // a text field keeps its own undo
      if (target && (target.isContentEditable || (target instanceof HTMLInputElement && !['range', 'checkbox', 'color', 'radio', 'button'].includes(target.type)) || target instanceof HTMLTextAreaElement)) return;
      const key = e.key.toLowerCase();
      if (key === 'z' || key === 'y') {
        e.preventDefault();
        this.step(key === 'y' || e.shiftKey ? 1 : -1);
      }
    });
    (row.querySelector('#save-project') as HTMLButtonElement).addEventListener('click', () => void this.save());
    const input = row.querySelector('#project-input') as HTMLInputElement;
    input.addEventListener('change', () => {
      const file = input.files?.[0];
      input.value = ''; // the same file again is a new request
      if (file) void this.open(file);
    });
    this.sync();
  }

  /**
   * Every design the designer shows: a step of the history, and autosaved. `live`: it came from a
   * panel control while it is being used; its frames until the control lets go make one step.
   */
  shown(spec: FabricSpec, live = false): void {
    const edit = this.inputGeneration;
    this.history.record(spec, live && edit === this.shownGeneration);
    this.shownGeneration = live ? edit : -1;
    this.autosave.schedule(spec, () => photoAppearancesOf(spec));
    this.sync();
  }

  /** The first design of the page: the address's spec, else the autosaved one; the autosave's photo yarns are known first. */
  static async firstDesign(fromUrl: unknown): Promise<unknown> {
    const saved = await readAutosave();
    for (const a of saved?.appearances ?? []) if (!isKnownAppearance(a.id)) registerAppearance(a);
    return fromUrl ?? saved?.spec ?? null;
  }

  private step(direction: 1 | -1): void {
    const spec = direction < 0 ? this.history.undo() : this.history.redo();
    this.sync();
    if (spec) this.controller.load(spec).catch(() => undefined); // (its errors are shown in #message)
  }

  private sync(): void {
    this.undoButton.disabled = !this.history.canUndo;
    this.redoButton.disabled = !this.history.canRedo;
  }

  private async save(): Promise<void> {
    const spec = this.controller.current;
    if (!spec) return;
    try {
      const doc = await projectDocument(spec, appearanceById);
      const name = `yarnlab-${spec.kind}-${spec.wales}x${spec.courses}.yarnlab.json`;
      download({ name, blob: new Blob([JSON.stringify(doc)], { type: 'application/json' }) });
    } catch (error) {
      this.say(userMessage(error));
    }
  }

  private async open(file: File): Promise<void> {
    try {
      const project = await readProject(await file.text());
      for (const a of project.appearances) registerAppearance(a);
      await this.controller.load(project.spec);
      this.say(null);
    } catch (error) {
      // a bad spec inside the project is shown by the controller under its control; the rest here
      if (!isSuperseded(error) && !(error instanceof Error && error.cause !== undefined)) this.say(`${file.name}: ${userMessage(error)}`);
    }
  }
}
