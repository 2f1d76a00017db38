import { describe, expect, it } from 'vitest';
import { EditHistory } from '../../../src/app/edit-history';

describe('EditHistory: undo and redo of design edits', () => {
  const history = () => new EditHistory<{ wales: number }>((s) => JSON.stringify(s));

  it('steps back and forth; a new edit drops what was undone', () => {
    const h = history();
    h.record({ wales: 16 });
    h.record({ wales: 20 });
    h.record({ wales: 24 });
    expect(h.undo()).toEqual({ wales: 20 });
    expect(h.undo()).toEqual({ wales: 16 });
    expect(h.undo()).toBeNull();
    expect(h.redo()).toEqual({ wales: 20 });
    h.record({ wales: 30 });
    expect(h.canRedo).toBe(false);
    expect(h.undo()).toEqual({ wales: 20 });
  });

  it('a drag (its frames merged) is one step; the undo\'s own state coming back is none', () => {
    const h = history();
    h.record({ wales: 16 });
    h.record({ wales: 17 }); // the drag's first frame: a step
    for (let v = 18; v <= 26; v++) h.record({ wales: v }, true);
    expect(h.undo()).toEqual({ wales: 16 });
    h.record({ wales: 16 }); // the undone state rendered
    expect(h.canRedo).toBe(true);
    expect(h.redo()).toEqual({ wales: 26 });
    expect(h.canRedo).toBe(false);
    // right after an undo or redo, an edit is a step of its own even if it would merge
    h.record({ wales: 40 }, true);
    expect(h.undo()).toEqual({ wales: 26 });
  });
});
