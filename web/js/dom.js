// Small DOM helpers shared by the pages: element building without innerHTML,
// so text from the API is never parsed as markup.

// el(tag, attrs, ...children) builds an element. attrs: `class`, `text`,
// `dataset` (object), `on` (object of event handlers), any other key is set
// as an attribute (false/null/undefined skip it, true sets it empty).
export function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attrs)) {
    if (value === null || value === undefined || value === false) continue;
    if (key === 'class') node.className = value;
    else if (key === 'text') node.textContent = value;
    else if (key === 'dataset') Object.assign(node.dataset, value);
    else if (key === 'on') for (const [type, fn] of Object.entries(value)) node.addEventListener(type, fn);
    else node.setAttribute(key, value === true ? '' : String(value));
  }
  append(node, children);
  return node;
}

// append(parent, children) appends nodes, strings (as text) and nested arrays.
export function append(parent, children) {
  for (const child of children.flat(Infinity)) {
    if (child === null || child === undefined || child === false) continue;
    parent.append(child instanceof Node ? child : document.createTextNode(String(child)));
  }
  return parent;
}

// replace(parent, ...children) empties parent, then appends children.
export function replace(parent, ...children) {
  parent.replaceChildren();
  return append(parent, children);
}

const kSvgNs = 'http://www.w3.org/2000/svg';

// svg(tag, attrs, ...children) builds an SVG element; attrs are attributes
// except `text` (text content).
export function svg(tag, attrs = {}, ...children) {
  const node = document.createElementNS(kSvgNs, tag);
  for (const [key, value] of Object.entries(attrs)) {
    if (value === null || value === undefined || value === false) continue;
    if (key === 'text') node.textContent = value;
    else node.setAttribute(key, String(value));
  }
  for (const child of children.flat(Infinity)) {
    if (child) node.append(child);
  }
  return node;
}
