import { describe, expect, it } from 'vitest';
import { PROJECT_VERSION, ProjectError, projectDocument, readProject } from '../../../src/app/project-file';
import { defaultSpec } from '../../../src/fabric/spec';
import { appearanceById, REGISTERED_APPEARANCES } from '../../../src/image/appearance-registry';
import type { YarnAppearance } from '../../../src/yarn/appearance';

/** A photo appearance as the photo pipeline registers one (here: the built-in fuzzy yarn's maps under a photo id). */
const photo: YarnAppearance = { ...appearanceById('builtin:fuzzy'), id: 'photo:abc123', label: 'my mohair.jpg' };
const spec = (() => {
  const s = defaultSpec(REGISTERED_APPEARANCES);
  return { ...s, yarns: [{ ...s.yarns[0], appearance: photo.id }, { ...s.yarns[0], id: 'b', appearance: 'builtin:red' }] };
})();
const byId = (id: string) => (id === photo.id ? photo : appearanceById(id));

describe('project files', () => {
  it('round-trip the spec and a photo appearance exactly (maps byte for byte); built-in yarns are not stored', async () => {
    const text = JSON.stringify(await projectDocument(spec, byId));
    const back = await readProject(text);
    expect(back.spec).toEqual(JSON.parse(JSON.stringify(spec)));
    expect(back.appearances.map((a) => a.id)).toEqual(['photo:abc123']);
    const a = back.appearances[0];
    expect([a.label, a.coreRatio, a.aspect, a.meanColor]).toEqual([photo.label, photo.coreRatio, photo.aspect, photo.meanColor]);
    for (const name of Object.keys(photo.maps) as (keyof YarnAppearance['maps'])[]) {
      expect([a.maps[name].width, a.maps[name].height]).toEqual([photo.maps[name].width, photo.maps[name].height]);
      expect(Buffer.from(a.maps[name].data).equals(Buffer.from(photo.maps[name].data)), name).toBe(true);
    }
    // gzipped: far smaller than the raw maps
    const raw = Object.values(photo.maps).reduce((n, m) => n + m.data.length, 0);
    expect(text.length).toBeLessThan(raw);
  });

  it('refuses, in one sentence, a newer version, a file that is not a project, and damaged ones', async () => {
    const good = await projectDocument(spec, byId);
    const maps = (good.appearances as { maps: Record<string, { rgba: string; width: number }> }[])[0].maps;
    const cases: [unknown, string | RegExp][] = [
      ['{"format": "yarnlab-project", ', 'The project file is damaged: it is not JSON.'],
      [{ version: 1, kind: 'weft-knit' }, 'This is not a Yarnlab project file (it has no "format": "yarnlab-project").'],
      [{ ...good, version: PROJECT_VERSION + 1 }, `This project was saved by a newer Yarnlab (project version ${PROJECT_VERSION + 1}); this one opens version 1. Update Yarnlab to open it.`],
      [{ ...good, spec: null }, 'The project file is damaged: it holds no spec.'],
      [{ ...good, appearances: [{ ...(good.appearances as object[])[0], maps: { ...maps, normal: { ...maps.normal, rgba: '%%%' } } }] }, 'The project file is damaged: appearances[0].maps.normal is not base64.'],
      [{ ...good, appearances: [{ ...(good.appearances as object[])[0], maps: { ...maps, ao: { ...maps.ao, width: maps.ao.width + 1 } } }] }, /^The project file is damaged: appearances\[0\]\.maps\.ao holds \d+ bytes, not the \d+ its size needs\.$/],
      [{ ...good, appearances: [{ ...(good.appearances as object[])[0], maps: { ...maps, albedo: { ...maps.albedo, rgba: btoa('not gzip') } } }] }, 'The project file is damaged: appearances[0].maps.albedo does not unpack.'],
      [{ ...good, appearances: [{ id: 'builtin:x' }] }, 'The project file is damaged: appearances[0] has no photo id.'],
    ];
    for (const [input, message] of cases) {
      const error = await readProject(input).catch((e: unknown) => e);
      expect(error).toBeInstanceOf(ProjectError);
      if (typeof message === 'string') expect((error as Error).message).toBe(message);
      else expect((error as Error).message).toMatch(message);
    }
  });
});
