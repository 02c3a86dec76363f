// What the browser tests know about the lessons beyond what the app publishes. The list of
// lessons is the app's own (`data-lessons`, in its order: lessonIds below), so a new lesson
// needs nothing here unless it draws a 3D figure.
//
// `FIGURES` lists, for each lesson whose 3D figure shows when it opens, the rotrender colours
// (helpers.mjs FIGURE_COLOURS: x, y, z, vector, result) it shows. For each, the tests count
// pixels of that colour at the darker shades only the 3D pass draws (egui's text in the same
// colour does not count), in every backend: a figure that silently fails to draw, as WebGPU
// can in headless chromium, fails the suite. Every other lesson is checked for a non-blank
// canvas and the right `data-lesson` id.

import { dataset } from './helpers.mjs';

export const FIGURES = {
  'basis-3d': ['x', 'y', 'z'],
  'euler-angles': ['x', 'y', 'z'], // the aircraft's body axes
  'gimbal-lock': ['x', 'y', 'z'], // the three rings
  'rotating-vectors': ['vector', 'result'], // p purple, r = q p q* orange
  slerp: ['result'], // the orange slerp path of the nose
};

/** Fewest shaded pixels of each listed colour a figure must show, at 900×400 or larger. */
export const MIN_SHADED_PIXELS = 50;

/** The lesson whose 3D view the drag test turns. */
export const DRAG_LESSON = 'basis-3d';

/** Every lesson's id, in the app's order, as the running page publishes them. */
export async function lessonIds(page) {
  const ids = (await dataset(page)).lessons?.split(' ').filter(Boolean) ?? [];
  if (ids.length === 0) throw new Error('the page publishes no data-lessons');
  for (const id of Object.keys(FIGURES)) {
    if (!ids.includes(id)) throw new Error(`lessons.mjs names '${id}', which the app does not list: remove it`);
  }
  return ids;
}
