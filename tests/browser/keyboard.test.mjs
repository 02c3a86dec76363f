// Keyboard only, every lesson with a Practice part, as WCAG 2.2 asks (2.1.1 Keyboard, 2.1.2 No
// Keyboard Trap, 2.4.3 Focus Order, 2.4.11 Focus Not Obscured, 4.1.3 Status Messages): no pointer event at all, only keys pressed and typed, and the page read. From
// the page itself (the focus on <body>), Tab walks the whole page once round, and on the way,
// as a keyboard user would:
// - the lesson's figure is turned with an arrow key (its state says it turned), or in §2.1, a
//   movable point is moved (its description says where it went, worked by hand); every other
//   point or handle a pointer drags is moved by an arrow key too (its description changes);
// - one exercise of the Practice part (opened by a link, as a teacher's class link opens it) is
//   answered and checked, until the page says "Right.".
// Then every control of the parallel DOM present at the end must have been reached, and no Tab
// may have left the focus where it was (a trap).
//
// Each control Tab focuses must be drawn inside the window (2.4.11, focus not obscured): the
// mirror asks egui to scroll it into view. egui lays out the whole lesson (its scroll area is
// not virtual), so the parallel DOM holds every control, below the visible part too; what Tab
// reached is compared with what is there at the end. The verdict must be in a live region.
//
// The answers are worked by hand from each generator (crates/rotlab/src/lessons/<dir>/
// exercises.rs) and the committed list (exercises.txt); the test checks first that the page
// shows the exercise the answer was worked for. The app is never asked for an answer.
//
// Both backends: the keys go through the same parallel DOM, but the figures and frames differ.

import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { BACKENDS, SHORT, assertNoProblems, dataset, openPage, settle, useBrowser, useServer, waitUntilRunning } from './helpers.mjs';

/**
 * The exercise solved in each lesson, and the figure turned.
 * - `kind`, `number`, `exercise`: the exercise and its line in exercises.txt
 *   ("<lesson> <kind> <number>: <exercise>").
 * - `answer`: the steps, in the order Tab reaches them: `{ field, type }` types into the text
 *   field of that accessible name (the label beside it, colon included), `{ choose }` presses
 *   Enter on the choice of that name; then Enter on Check.
 * - `why`: the hand derivation.
 * - `turn`: the control the arrow key goes to, found by its accessible name and kind
 *   (aria-roledescription), and what it shows before and after; `null` where the lesson has no
 *   figure that takes the keyboard.
 */
const PLAN = [
  {
    lesson: 'rotation-2d',
    kind: 0, // read the angle
    number: 0,
    exercise: 'theta=90',
    answer: [{ field: 'θ in degrees:', type: '90' }],
    why: 'R(90°) = [[0, −1], [1, 0]]: its first column (cos θ, sin θ) = (0, 1), so θ = atan2(1, 0) = 90°',
    // Figure 3's x-axis tip starts at (cos 30°, sin 30°) = (0.866, 0.5): "at (0.87, 0.5): 30°".
    // → moves it by the step 0.1 from the multiple of 0.1 nearest: x = 0.9 + 0.1 = 1, y stays
    // 0.5, at atan2(0.5, 1) = 26.57°.
    turn: { name: 'x-axis tip', kind: 'movable point', key: 'ArrowRight', description: ['at (0.87, 0.5): 30°', 'at (1, 0.5): 26.6°'] },
  },
  {
    lesson: 'basis-3d',
    kind: 0, // type the missing column
    number: 0,
    exercise: 'axis=z theta=135 col=2',
    answer: [{ field: 'column:', type: '-sqrt(2)/2, -sqrt(2)/2, 0' }],
    why: 'column 2 of Rz(135°) is where y0 = (0, 1, 0) goes: (−sin 135°, cos 135°, 0) = (−√2/2, −√2/2, 0)',
    // OrbitCamera::default() looks from yaw −62°. ← turns as a drag to the left: the yaw snaps
    // to the nearest multiple of 15° (−60°) and goes one step up, −45°, kept in [0°, 360°): 315°.
    turn: { name: '3D view of the rotated basis vectors', kind: 'figure', key: 'ArrowLeft', yaw: [-62, 315] },
  },
  {
    lesson: 'euler-angles',
    kind: 2, // which order is which?
    number: 0,
    exercise: 'a=ZYX b=XYZ z=-30 y=-90 x=45',
    answer: [{ choose: 'A is ZYX, B is XYZ' }],
    why: 'a=ZYX: A is ZYX. By hand: Rz leaves its own row alone, so ZYX\'s third row is that of Ry(−90°)·Rx(45°), (−sin y, cos y sin x, cos y cos x) = (1, 0, 0): A\'s',
    // The aircraft's camera starts at yaw −28°: nearest multiple of 15° is −30°, one step up
    // −15°, that is 345°.
    turn: { name: '3D view of the aircraft turned by the Euler angles', kind: 'figure', key: 'ArrowLeft', yaw: [-28, 345] },
  },
  {
    lesson: 'gimbal-lock',
    kind: 0, // lock it
    number: 0,
    exercise: 'order=XYX',
    answer: [{ field: 't1, t2, t3 in degrees:', type: '30, 0, 20' }],
    why: 'XYX is a proper Euler order (first and last axis the same): at t2 = 0 the third turn is about the first axis again, a lock whatever t1 and t3',
    turn: { name: '3D view of a three-ring gimbal holding the aircraft', kind: 'figure', key: 'ArrowLeft', yaw: [-62, 315] },
  },
  {
    lesson: 'quaternions',
    kind: 0, // fill the table
    number: 0,
    exercise: 'row=j col=i',
    answer: [{ choose: '−k' }], // U+2212, as the page writes it
    why: 'j·i: j → i goes backwards round the cycle i → j → k → i, so it is minus the third unit: −k (ij = k, ji = −k)',
    turn: null, // no 3D figure, and this exercise has no ghost figure
  },
  {
    lesson: 'rotating-vectors',
    kind: 1, // predict q p q*
    number: 0,
    exercise: 'axis=1,1,1 angle=120 v=-2,-1,-2',
    answer: [{ field: 'q p q* as x, y, z:', type: '-2, -2, -1' }],
    why: '120° about (1, 1, 1) sends x → y → z → x: R = [[0, 0, 1], [1, 0, 0], [0, 1, 0]], (a, b, c) → (c, a, b); v = (−2, −1, −2) → (−2, −2, −1)',
    turn: {
      name: 'The unit sphere with the axis, the vector p (purple), its image r (orange) and the arc between them',
      kind: 'figure',
      key: 'ArrowLeft',
      yaw: [-62, 315],
    },
  },
  {
    lesson: 'cost',
    kind: 0, // count per point
    number: 2,
    exercise: 'method=matrix',
    answer: [{ field: '× and +:', type: '9, 6' }],
    why: 'M v: each of its 3 entries is a row of M dotted with v, 3 × and 2 +: 9 × and 6 +',
    turn: null, // charts only, which take no keys
  },
  {
    lesson: 'usability',
    kind: 0, // Arcball angle
    number: 0,
    exercise: 'ask=arc arc=15',
    answer: [{ field: 'degrees:', type: '15' }],
    why: 'ask=arc: the object is to turn by 2 × 15° = 30°; the Arcball turns by twice the arc dragged, so the arc is 30° / 2 = 15°',
    turn: { name: 'The target orientation (left) and yours (right)', kind: 'figure', key: 'ArrowLeft', yaw: [-62, 315] },
  },
  {
    lesson: 'slerp',
    kind: 0, // the midpoint
    number: 0,
    exercise: 'axis=1,0,0 angle=150',
    answer: [{ field: 'angle in degrees:', type: '75' }],
    why: 'q_b turns by 150° about x and t = 1/2 (no t in the line): slerp turns at constant speed, so half of 150°, 75°, about x',
    turn: {
      name: 'The aircraft between orientations A and B with the nose paths of slerp, nlerp, lerp and Euler lerp',
      kind: 'figure',
      key: 'ArrowLeft',
      yaw: [-62, 315],
    },
  },
  {
    lesson: 'conclusion',
    kind: 0, // memory
    number: 1,
    exercise: 'form=3 n=1000 precision=f64',
    answer: [{ field: 'bytes:', type: '32000' }],
    why: 'form 3 is the unit quaternion (the table\'s fourth form): 4 numbers of 8 bytes in f64, 32 bytes; 1000 of them, 32000 bytes',
    turn: null, // no figure
  },
];

/** Enough Tabs to go round the longest lesson (§2.1 has about a hundred stops) twice. */
const MAX_TABS = 400;

/** The element with the focus: a stable key (the node for elements of the parallel DOM), what
 * it is as a screen reader names it, and where it is. */
const focused = (page) =>
  page.evaluate(() => {
    const el = document.activeElement;
    if (!el || el === document.body || el === document.documentElement) {
      return { key: 'body', what: 'the page itself (<body>)', inMirror: false, inPractice: false };
    }
    const tag = el.tagName.toLowerCase();
    const inMirror = !!el.closest('#a11y');
    const name = el.getAttribute('aria-label') ?? el.textContent.trim();
    const role = el.getAttribute('role') ?? (tag === 'input' ? `input[${el.type}]` : tag);
    const practice = [...document.querySelectorAll('#a11y h2')].find((h) => h.textContent === 'Practice');
    const after = !!practice && !!(practice.compareDocumentPosition(el) & Node.DOCUMENT_POSITION_FOLLOWING);
    let key = el.id ? `#${el.id}` : `${tag}[aria-label="${el.getAttribute('aria-label') ?? ''}"]`;
    if (inMirror && el.dataset.node) key = `node ${el.dataset.node}`;
    const kind = el.getAttribute('aria-roledescription');
    return {
      key,
      node: el.dataset.node,
      tag,
      name,
      kind,
      inMirror,
      inPractice: inMirror && after,
      what: `${kind ?? role} "${name.slice(0, 70)}"${inMirror ? '' : ' (outside the parallel DOM)'}`,
    };
  });

/** Where the focused element of the mirror is placed, as [left, top, width, height] in the
 * window: egui's bounds of its control, as the mirror's offsets give them (they leave out any
 * scrolling the browser did to the invisible mirror itself to show the element). With
 * `inSightOnly`, null while that is outside the window (a function the page waits on; the
 * page's CSP refuses a string to evaluate). In the page. */
function focusPlaced(inSightOnly) {
  const el = document.activeElement;
  let [left, top] = [0, 0];
  for (let e = el; e && e.id !== 'a11y'; e = e.offsetParent) {
    left += e.offsetLeft;
    top += e.offsetTop;
  }
  const [width, height] = [el.offsetWidth, el.offsetHeight];
  const inSight = top + height > 0 && top < innerHeight && left + width > 0 && left < innerWidth;
  return inSightOnly && !inSight ? null : [left, top, width, height];
}

/** The description (aria-description) of the mirror's element for egui node `node`. */
const descriptionOf = (page, node) => page.evaluate((n) => document.getElementById(`a11y-${n}`)?.getAttribute('aria-description'), node);

/** Waits up to `timeout` ms for the description of `node` to be (`same`) or stop being (not
 * `same`) `text`; whether it did. */
const descriptionBecomes = (page, node, text, same, timeout) =>
  page
    .waitForFunction(
      ({ n, text, same }) => (document.getElementById(`a11y-${n}`)?.getAttribute('aria-description') === text) === same,
      { n: node, text, same },
      { timeout, polling: 50 },
    )
    .then(() => true, () => false);

/** What Tab can reach in the parallel DOM now, as the browser decides it: controls and elements
 * with a tabindex of 0 or more, not disabled, rendered. */
const tabbable = (page) =>
  page.evaluate(() =>
    [...document.querySelectorAll('#a11y :is(button, input, textarea, select, a[href], [tabindex])')]
      .filter((el) => el.tabIndex >= 0 && !el.disabled && el.checkVisibility())
      .map((el) => {
        const name = el.getAttribute('aria-label') ?? el.textContent.trim();
        const role = el.getAttribute('aria-roledescription') ?? el.getAttribute('role') ?? el.tagName.toLowerCase();
        return { key: `node ${el.dataset.node}`, what: `${role} "${name.slice(0, 70)}"`, kind: el.getAttribute('aria-roledescription') };
      }),
  );

/** The lesson's camera yaw in degrees (the state keeps radians). */
const yaw = async (page) => JSON.parse((await dataset(page)).lessonState).camera.yaw * (180 / Math.PI);

/** The arrow key on the control that has the focus; a problem, or null. */
async function turn(page, plan, at) {
  const t = plan.turn;
  if (t.yaw) {
    const [from, to] = t.yaw;
    const start = await yaw(page);
    if (Math.abs(start - from) > 1e-3) return `the view started at yaw ${start}°, not ${from}°: the hand-derived turn no longer applies`;
    await page.keyboard.press(t.key);
    const turned = await page
      .waitForFunction(
        (want) => Math.abs(JSON.parse(document.documentElement.dataset.lessonState).camera.yaw * (180 / Math.PI) - want) < 1e-3,
        to,
        { timeout: 5_000, polling: 50 },
      )
      .then(() => true, () => false);
    return turned ? null : `${t.key} on the figure turned the view from yaw ${from}° to ${await yaw(page)}°, not to ${to}°`;
  }
  const [from, to] = t.description;
  const start = await descriptionOf(page, at.node);
  if (start !== from) return `the ${t.kind} "${t.name}" started ${JSON.stringify(start)}, not ${JSON.stringify(from)}`;
  await page.keyboard.press(t.key);
  const moved = await descriptionBecomes(page, at.node, to, true, 5_000);
  return moved ? null : `${t.key} on the ${t.kind} "${t.name}" left it ${JSON.stringify(await descriptionOf(page, at.node))}, not ${JSON.stringify(to)}`;
}

/** What a pointer drags on a figure, made a control of its own (widgets::keys::movable). */
const MOVABLE = new Set(['movable point', 'movable direction']);

/** An arrow key on the movable thing that has the focus: → (or ↑, where → is at a limit) must
 * move it, which its description says; a problem, or null. */
async function nudge(page, at) {
  const before = await descriptionOf(page, at.node);
  for (const key of ['ArrowRight', 'ArrowUp']) {
    await page.keyboard.press(key);
    if (await descriptionBecomes(page, at.node, before, false, 2_000)) return null;
  }
  return `→ and ↑ on the ${at.kind} "${at.name}" left it ${JSON.stringify(before)}`;
}

/** One answer step on the control that has the focus; a problem, or null. */
async function answerStep(page, step) {
  if (step.choose !== undefined) {
    await page.keyboard.press('Enter'); // a <button>: Enter clicks it
    const chosen = await page
      .waitForFunction(() => document.activeElement?.getAttribute('aria-pressed') === 'true', null, { timeout: 5_000, polling: 50 })
      .then(() => true, () => false);
    return chosen ? null : `Enter on the choice "${step.choose}" did not choose it`;
  }
  await page.keyboard.type(step.type);
  // The mirror writes egui's text back as the field's value attribute: egui took the answer.
  const taken = await page
    .waitForFunction((want) => document.activeElement?.getAttribute('value') === want, step.type, { timeout: 5_000, polling: 50 })
    .then(() => true, () => false);
  return taken ? null : `typed ${JSON.stringify(step.type)} into "${step.field}", egui's field holds ${JSON.stringify(await page.evaluate(() => document.activeElement?.getAttribute('value')))}`;
}

/** Enter on Check, then the verdict the page shows ("Right. …" or "Not yet. …"), or null,
 * and whether a polite live region says it too (a status message, WCAG 4.1.3: a screen reader
 * hears it without leaving Check). */
async function check(page) {
  await page.keyboard.press('Enter');
  const verdict = await page
    .waitForFunction(() => [...document.querySelectorAll('#a11y p')].map((p) => p.textContent).find((t) => /^(Right|Not yet)\./.test(t)), null, {
      timeout: 10_000,
      polling: 50,
    })
    .then((h) => h.jsonValue(), () => null);
  const said = await page.evaluate((v) => [...document.querySelectorAll('#a11y [aria-live="polite"]')].some((e) => e.textContent === v), verdict);
  return { verdict, said };
}

/** Tab from the page round the whole page once, doing the plan's steps where they come.
 * Returns the problems found and what the walk saw. */
async function walk(page, plan) {
  const problems = [];
  const stops = [];
  const seen = new Set();
  const done = { turned: !plan.turn, answered: 0, verdict: null, moved: new Set() };
  // The page itself: eframe focuses the canvas at start. blur() (the one call that is not a
  // key) leaves <body> focused; Chrome keeps its starting point, so Tab goes on from the canvas:
  // to eframe's text agent just after it, then the mirror; or, if eframe takes the focus back
  // to the canvas meanwhile, egui's own Tab there.
  await page.evaluate(() => document.activeElement?.blur());
  await settle(page, 2);
  assert.equal((await focused(page)).key, 'body', 'the walk starts from the page');
  let ended = null;
  for (let n = 1; n <= MAX_TABS && ended === null; n++) {
    await page.keyboard.press('Tab');
    // The frames that follow: egui takes the focus, and may move it.
    await settle(page, 2);
    const at = await focused(page);
    const last = stops.at(-1);
    if (last && at.key === last.key) {
      const canvas = at.key === '#rotlab-canvas';
      problems.push(
        `keyboard trap: Tab number ${n} left the focus on ${at.what}, as Tab number ${n - 1} did${
          canvas ? " (the canvas hands Tab to egui's own focus: eframe prevents Tab's default while the canvas has the page's focus)" : ''
        }`,
      );
      ended = `trapped on ${at.what}`;
      continue;
    }
    // <body> is where the focus is between the page's last control and its first.
    if (at.key !== 'body' && seen.has(at.key)) {
      ended = `back round at ${at.what}`;
      continue;
    }
    seen.add(at.key);
    stops.push(at);
    // Focus not obscured (WCAG 2.4.11): egui scrolls the focused control into view (it may
    // take a few frames). Where egui draws it is where the mirror placed its element: the
    // offsets, which leave out any scrolling the browser did to the (invisible) mirror itself.
    if (at.inMirror) {
      const shown = await page.waitForFunction(focusPlaced, true, { timeout: 3_000, polling: 50 }).then(() => true, () => false);
      if (!shown) problems.push(`Tab number ${n} focused ${at.what} out of sight, at ${await page.evaluate(focusPlaced, false)}`);
    }
    if (!done.turned && at.inMirror && !at.inPractice && at.name === plan.turn.name && at.kind === plan.turn.kind) {
      const problem = await turn(page, plan, at);
      if (problem) problems.push(problem);
      done.turned = true;
      done.moved.add(at.key);
    } else if (at.inMirror && MOVABLE.has(at.kind)) {
      const problem = await nudge(page, at);
      if (problem) problems.push(problem);
      done.moved.add(at.key);
    }
    if (!at.inPractice) continue;
    const step = plan.answer[done.answered];
    if (step?.field !== undefined && ['input', 'textarea'].includes(at.tag) && at.name === step.field) {
      const problem = await answerStep(page, step);
      if (problem) problems.push(problem);
      done.answered++;
    } else if (step?.choose !== undefined && at.tag === 'button' && at.name === step.choose) {
      const problem = await answerStep(page, step);
      if (problem) problems.push(problem);
      done.answered++;
    } else if (!step && done.verdict === null && at.tag === 'button' && at.name === 'Check') {
      const { verdict, said } = await check(page);
      done.verdict = verdict ?? '';
      if (!done.verdict.startsWith('Right.')) {
        problems.push(done.verdict ? `the answer was checked and the page says: ${done.verdict}` : 'Enter on Check: the page showed no verdict');
      } else if (!said) {
        problems.push(`the verdict "${done.verdict}" is in no live region: a screen reader on Check does not hear it`);
      }
    }
  }
  if (ended === null) {
    ended = `not back round after ${MAX_TABS} Tabs`;
    problems.push(`${MAX_TABS} Tabs did not bring the focus back to a control already visited (last: ${stops.at(-1)?.what})`);
  }
  return { problems, stops, done, ended };
}

const server = useServer();

for (const backend of BACKENDS) {
  describe(`${backend.name}: keyboard only, every lesson`, () => {
    const browser = useBrowser(backend.flags);

    for (const plan of PLAN) {
      const turning = plan.turn ? `; ${plan.turn.key} moves the ${plan.turn.kind}` : '';
      test(`${plan.lesson}: Tab goes round every control with no trap${turning}; exercise ${plan.kind} ${plan.number} is solved`, async () => {
        const { page, problems: pageProblems } = await openPage(browser.context, server.url);
        try {
          // Each frame an input causes costs less in a short window (helpers.mjs SHORT).
          await page.setViewportSize(SHORT);
          await page.goto(`${server.url}?backend=${backend.query}#${plan.lesson}?v=1&practice.kind=${plan.kind}&practice.number=${plan.number}`);
          await waitUntilRunning(page);
          const line = `${plan.lesson} ${plan.kind} ${plan.number}: ${plan.exercise}`;
          await page.waitForFunction((want) => document.documentElement.dataset.exercise === want, line, { timeout: 10_000, polling: 50 }).catch(async () => {
            throw new Error(`the answer was worked for '${line}'; the page shows '${(await dataset(page)).exercise}'`);
          });
          if (!plan.turn) {
            const figures = await page.locator('#a11y [aria-roledescription="figure"]').count();
            assert.equal(figures, 0, `${plan.lesson}: the plan turns no figure, yet the parallel DOM has ${figures} that take the keyboard`);
          }

          const { problems, stops, done, ended } = await walk(page, plan);

          const reached = new Set(stops.filter((s) => s.inMirror).map((s) => s.key));
          const present = await tabbable(page);
          const missed = present.filter((c) => !reached.has(c.key));
          console.log(`${backend.name} ${plan.lesson}: ${stops.length} stops, ${present.length - missed.length} of ${present.length} controls; ${ended}`);
          if (reached.size === 0) {
            problems.push(`Tab never entered the parallel DOM (stops: ${stops.map((s) => s.what).join(', ')}): none of its ${present.length} controls was reached`);
          } else if (missed.length > 0) {
            problems.push(`${missed.length} of ${present.length} controls never reached by Tab: ${missed.map((c) => c.what).join('; ')}`);
          }
          if (!done.turned) problems.push(`Tab never reached the ${plan.turn.kind} "${plan.turn.name}"`);
          // Every point and handle a pointer drags was moved from the keyboard too.
          const unmoved = present.filter((c) => MOVABLE.has(c.kind) && !done.moved.has(c.key));
          if (unmoved.length > 0) problems.push(`never moved from the keyboard: ${unmoved.map((c) => c.what).join('; ')}`);
          console.log(`${backend.name} ${plan.lesson}: ${done.moved.size} turned or moved by the keys`);
          if (done.answered < plan.answer.length) {
            const step = plan.answer[done.answered];
            problems.push(`Tab never reached, in the Practice part, ${step.field !== undefined ? `the field "${step.field}"` : `the choice "${step.choose}"`}`);
          } else if (done.verdict === null) {
            problems.push('Tab never reached the Check button after the answer');
          }
          assert.equal((await dataset(page)).lesson, plan.lesson, 'no key changed the lesson');
          assert.deepEqual(problems, [], `${plan.lesson} by keyboard alone (${plan.why}):\n  ${problems.join('\n  ')}`);
          assertNoProblems(pageProblems, `${backend.name} ${plan.lesson} keyboard`);
        } finally {
          await page.close();
        }
      });
    }
  });
}
