// The browser's own accessibility tree, as a screen reader gets it (the devtools protocol's
// Accessibility.getFullAXTree): built by chromium from the parallel DOM, not from anything the
// app says of itself. Every lesson: each control has a role and a name, sliders their value
// and range, the lesson its headings, and the page a title that names the lesson; the numbers
// are there (a matrix read from the tree is R_x(θ) worked out here); and a value set through
// the tree moves the figure, whose description follows. Both backends.

import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { lessonIds } from './lessons.mjs';
import { BACKENDS, SHORT, assertNoProblems, differingFraction, openPage, screenshot, settle, showLesson, useBrowser, useServer, waitForLesson, waitUntilRunning } from './helpers.mjs';

const server = useServer();

/** Roles a learner acts on: each needs a name (WCAG 4.1.2). */
const INTERACTIVE = new Set(['button', 'checkbox', 'radio', 'slider', 'spinbutton', 'textbox', 'link', 'combobox', 'switch', 'tab', 'menuitem', 'application']);
/** Roles with a value in a range: each needs the value, the minimum and the maximum. */
const RANGED = new Set(['slider']);

/** The tree's nodes that a screen reader meets (ignored ones left out), in a simple form. */
async function tree(cdp) {
  const { nodes } = await cdp.send('Accessibility.getFullAXTree');
  return nodes
    .filter((n) => !n.ignored)
    .map((n) => ({
      role: n.role?.value ?? '',
      name: n.name?.value ?? '',
      value: n.value?.value,
      description: n.description?.value ?? '',
      properties: Object.fromEntries((n.properties ?? []).map((p) => [p.name, p.value?.value])),
      domNode: n.backendDOMNodeId,
    }));
}

/** The numbers in a text, read as a person would (a minus sign or a hyphen). */
const numbers = (text) => [...text.replaceAll('−', '-').matchAll(/-?\d+(\.\d+)?/g)].map((m) => Number(m[0]));

for (const backend of BACKENDS) {
  describe(`${backend.name}: the accessibility tree`, () => {
    const browser = useBrowser(backend.flags);

    /** §2.2 at R_x(40°), in a short window, with a devtools session to read its tree. */
    const openRx40 = async () => {
      const { page, problems } = await openPage(browser.context, server.url);
      await page.setViewportSize(SHORT);
      await page.goto(`${server.url}?backend=${backend.query}#basis-3d?v=1&axis=X&theta_deg=40`);
      await waitUntilRunning(page);
      await waitForLesson(page, 'basis-3d');
      return { page, problems, cdp: await browser.context.newCDPSession(page) };
    };

    test('every lesson: every control has a role and a name, sliders their value and range, and the lesson its headings', async () => {
      const { page, problems } = await openPage(browser.context, server.url);
      await page.setViewportSize(SHORT);
      await page.goto(`${server.url}?backend=${backend.query}`);
      await waitUntilRunning(page);
      const cdp = await browser.context.newCDPSession(page);
      const found = [];
      for (const id of await lessonIds(page)) {
        await showLesson(page, id);
        const nodes = await tree(cdp);
        const controls = nodes.filter((n) => INTERACTIVE.has(n.role));
        if (controls.length < 5) found.push(`${id}: only ${controls.length} controls in the tree`);
        for (const n of controls) {
          if (!n.name.trim()) found.push(`${id}: a ${n.role} with no name`);
          if (RANGED.has(n.role)) {
            const { valuemin, valuemax } = n.properties;
            const value = Number(n.value);
            if (!Number.isFinite(value) || !Number.isFinite(valuemin) || !Number.isFinite(valuemax) || value < valuemin || value > valuemax) {
              found.push(`${id}: ${n.role} '${n.name}' has value ${n.value} in [${valuemin}, ${valuemax}]`);
            }
          }
        }
        const headings = nodes.filter((n) => n.role === 'heading');
        const title = headings.find((h) => h.properties.level === 1 && h.name.trim());
        if (!title) {
          found.push(`${id}: no level-1 heading (headings: ${headings.map((h) => `${h.properties.level} '${h.name}'`).join(', ')})`);
        } else if (!(await page.title()).includes(title.name)) {
          // WCAG 2.4.2: the page's title says which lesson it shows.
          found.push(`${id}: the page is titled '${await page.title()}', not after its lesson '${title.name}'`);
        }
        if (!headings.some((h) => h.properties.level === 2 && h.name === 'Practice') && id !== 'converter' && id !== 'errata' && id !== 'assignment') {
          found.push(`${id}: no 'Practice' heading at level 2`);
        }
      }
      assert.deepEqual(found, [], found.join('\n'));
      assertNoProblems(problems, `${backend.name} tree`);
      await page.close();
    });

    test("the tree holds the lesson's numbers: R_x(40°) read from it, entry by entry", async () => {
      const { page, problems, cdp } = await openRx40();
      const matrices = (await tree(cdp)).filter((n) => n.name.startsWith('matrix: '));
      // R_x(θ) = [1 0 0; 0 cos θ −sin θ; 0 sin θ cos θ], by hand, in the three decimals shown.
      const t = (40 * Math.PI) / 180;
      const want = [1, 0, 0, 0, Math.cos(t), -Math.sin(t), 0, Math.sin(t), Math.cos(t)];
      const numeric = matrices.map((m) => numbers(m.name.slice('matrix: '.length))).find((v) => v.length === 9);
      assert.ok(numeric, `a 3×3 matrix of numbers in the tree; found: ${matrices.map((m) => m.name).join(' | ')}`);
      numeric.forEach((v, i) => assert.ok(Math.abs(v - want[i]) <= 0.0005, `entry ${i}: ${v}, R_x(40°) has ${want[i].toFixed(3)}`));
      assertNoProblems(problems, `${backend.name} tree numbers`);
      await page.close();
    });

    test('a value set through the tree moves the figure, and its description follows', async () => {
      const { page, problems, cdp } = await openRx40();
      const figureOf = (nodes) => nodes.find((n) => n.properties.roledescription === 'figure' || n.description.startsWith('Rx('));
      const before = await tree(cdp);
      assert.match(figureOf(before)?.description ?? '', /^Rx\(40°\)/, 'the figure says what it shows');
      const slider = before.find((n) => n.role === 'slider' && n.name === 'θ slider');
      assert.ok(slider, `the θ slider in the tree: ${before.filter((n) => n.role === 'slider').map((n) => n.name)}`);
      const shot = await screenshot(page, `${backend.name}/tree-before`);
      // As assistive technology sets a value: on the tree's node, which is the page's element.
      const { object } = await cdp.send('DOM.resolveNode', { backendNodeId: slider.domNode });
      await cdp.send('Runtime.callFunctionOn', {
        objectId: object.objectId,
        functionDeclaration: 'function (v) { this.value = v; this.dispatchEvent(new Event("input", { bubbles: true })); }',
        arguments: [{ value: '90' }],
      });
      await settle(page, 4);
      // The description settles after 0.7 s (widgets::describe); the figure moves at once.
      const after = await screenshot(page, `${backend.name}/tree-after`);
      assert.ok(differingFraction(shot, after) > 0.005, 'the figure moved');
      let description = '';
      for (let i = 0; i < 40 && !description.startsWith('Rx(90°)'); i++) {
        await page.waitForTimeout(100);
        description = figureOf(await tree(cdp))?.description ?? '';
      }
      // R_x(90°) by hand: x stays, y goes to z, z to −y.
      assert.match(description, /^Rx\(90°\): x_r points to \(1, 0, 0\), y_r to \(0, 0, 1\), z_r to \(0, [−-]1, 0\)/);
      assertNoProblems(problems, `${backend.name} tree set value`);
      await page.close();
    });
  });
}
