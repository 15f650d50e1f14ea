// Building the panels' DOM without innerHTML, so no datum from a file or the API is ever parsed as markup.
export function el(tag, attributes = {}, ...children) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes)) {
    if (key.startsWith('on')) node.addEventListener(key.slice(2), value);
    else if (key === 'text') node.textContent = value;
    else if (value === true) node.setAttribute(key, '');
    else if (value !== false && value !== undefined && value !== null) node.setAttribute(key, value);
  }
  for (const child of children.flat()) {
    if (child !== null && child !== undefined) node.append(child instanceof Node ? child : String(child));
  }
  return node;
}

// A message line that says what happened: ok (green) or bad (red).
export function say(target, text, ok = true) {
  target.replaceChildren(el('div', { class: `message ${ok ? 'ok' : 'bad'}`, text }));
}

export function fieldsTable(object) {
  return el('pre', { class: 'fields', text: JSON.stringify(object, null, 2) });
}

// "x y z qx qy qz qw" → {position, orientation}; throws naming what is wrong.
export function parsePose(text, what) {
  const numbers = text.trim().split(/[\s,]+/).map(Number);
  if (numbers.length !== 7 || numbers.some((n) => !Number.isFinite(n))) {
    throw new Error(`${what}: expected seven numbers, x y z qx qy qz qw`);
  }
  return { position: numbers.slice(0, 3), orientation: numbers.slice(3) };
}

export function poseText(pose) {
  return [...pose.position, ...pose.orientation].map((v) => +v.toFixed(6)).join(' ');
}
