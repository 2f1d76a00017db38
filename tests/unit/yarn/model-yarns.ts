/** One yarn of each model (ids a–d: tube, grooved ribbon, ribbon, plied), for tests that run every model through a build. */
export const MODEL_YARNS = [
  { id: 'a', model: 'tube', coreDiameter: 1, appearance: 'builtin:smooth' },
  { id: 'b', model: 'grooved-ribbon', coreDiameter: 0.9, appearance: 'builtin:fuzzy' },
  { id: 'c', model: 'ribbon', coreDiameter: 0.8, appearance: 'builtin:red' },
  { id: 'd', model: 'plied', coreDiameter: 0.7, plies: 3, appearance: 'builtin:red' },
];
