// What each lesson should show, for the browser tests. Update it when a lesson gains, loses
// or recolours a 3D figure.
//
// `figure` lists the rotrender colours (helpers.mjs FIGURE_COLOURS: x, y, z, vector, result)
// that the lesson's 3D figure shows when it opens. For each, the tests count pixels of that
// colour at the darker shades only the 3D pass draws (egui's text in the same colour does not
// count), in every backend: a figure that silently fails to draw, as WebGPU can in headless
// chromium, fails the suite. Lessons with `figure: []` are checked for a non-blank canvas and
// the right `data-lesson` id.
//
// Every lesson the app lists must be here and every entry here must be in the app: the walk
// through the lessons (Page Down, in the app's order) fails naming the id to add or remove.

export const LESSONS = {
  'rotation-2d': { figure: [] }, // 2D, drawn with egui's painter
  'basis-3d': { figure: ['x', 'y', 'z'] },
  'euler-angles': { figure: ['x', 'y', 'z'] }, // the aircraft's body axes
  'gimbal-lock': { figure: ['x', 'y', 'z'] }, // the three rings
  quaternions: { figure: [] },
  'rotating-vectors': { figure: ['vector', 'result'] }, // p purple, r = q p q* orange
  cost: { figure: [] },
  slerp: { figure: ['result'] }, // the orange slerp path of the nose
  converter: { figure: [] }, // coloured text only
  errata: { figure: [] },
};

/** Fewest shaded pixels of each listed colour a figure must show at 1280×800. */
export const MIN_SHADED_PIXELS = 50;

/** The lesson whose 3D view the drag test turns. */
export const DRAG_LESSON = 'basis-3d';

/** The lesson the app opens first (no fragment, or a fragment that names no lesson). */
export const FIRST_LESSON = 'rotation-2d';

/** Two controls per lesson that change its state when clicked, as points at the window size
 * given (1280×800 unless `viewport` says), read off the browser's screenshots of the page at
 * that size (test-results/browser/). The links
 * test clicks them and fails naming the lesson when its state did not change in two places:
 * after a layout change, update the points here. The errata page has no settings. */
export const CONTROLS = {
  'rotation-2d': { clicks: [[625, 133], [773, 563]] }, // the θ slider's left end; "rotate the vector"
  'basis-3d': { clicks: [[990, 214], [860, 238]] }, // "Z axis"; the θ slider
  'euler-angles': { clicks: [[979, 422], [900, 147]] }, // "fixed (world) axes"; the yaw slider
  'gimbal-lock': { clicks: [[832, 298], [1162, 178]] }, // "Middle angle to 90°"; "extrinsic"
  quaternions: { clicks: [[392, 174], [1016, 333]] }, // "Next step"; "Show the essay's Table 1"
  'rotating-vectors': { clicks: [[962, 186], [1016, 358]] }, // "z axis"; "Use −q"
  cost: { viewport: { width: 1280, height: 1400 }, clicks: [[471, 1029], [600, 1339]] }, // "1e3"; "Renormalize"
  slerp: { clicks: [[1018, 334], [850, 310]] }, // "the long arc"; the t slider
  converter: { clicks: [[872, 196], [910, 144]] }, // "radians"; "Quaternion"
  errata: { clicks: [] },
};

/** At 1280×800: the top bar's About button, and the About box's "Start over". */
export const ABOUT_BUTTON = [1243, 12];
export const START_OVER_BUTTON = [461, 200];
