// The file-level dependency graph of a Rust crate, read off its source, for the invariant that no
// two source files depend on each other (tests/invariants.test.mjs). A file depends on another
// when it names an item defined there: through `use` (re-exports followed to the file that
// defines the item) or an inline `crate::…` / `super::…` / `self::…` path. `mod` declarations
// are the module tree, not dependencies, so a parent that declares a child is not an edge.

/** Source without comments and string literals, so neither can fake a dependency. */
export function stripRust(text) {
  return text
    .replace(/\/\*[\s\S]*?\*\//g, '')
    .replace(/\/\/.*$/gm, '')
    .replace(/"(?:[^"\\]|\\.)*"/g, '""');
}

/** The module path of a source file relative to the crate's src/: lib.rs → [], a/mod.rs → [a]. */
export function modulePath(file) {
  const parts = file.replace(/\.rs$/, '').split('/');
  if (parts.length === 1 && parts[0] === 'lib') return [];
  if (parts[parts.length - 1] === 'mod') parts.pop();
  return parts;
}

/** Expands a use tree (`a::{b, c::{d as e}, self}`) into [path segments, local name] pairs. */
export function expandUseTree(tree, prefix = []) {
  tree = tree.trim();
  const brace = tree.indexOf('{');
  if (brace < 0) {
    const [path, alias] = tree.split(/\s+as\s+/);
    const segs = [...prefix, ...path.split('::').map((s) => s.trim()).filter(Boolean)];
    if (segs[segs.length - 1] === 'self') segs.pop();
    return [[segs, (alias ?? segs[segs.length - 1] ?? '').trim()]];
  }
  const head = tree.slice(0, brace).replace(/::\s*$/, '');
  const base = [...prefix, ...head.split('::').map((s) => s.trim()).filter(Boolean)];
  const inner = tree.slice(brace + 1, tree.lastIndexOf('}'));
  const items = [];
  let depth = 0;
  let start = 0;
  for (let i = 0; i <= inner.length; i++) {
    const ch = inner[i];
    if (ch === '{') depth++;
    else if (ch === '}') depth--;
    else if ((ch === ',' || i === inner.length) && depth === 0) {
      const item = inner.slice(start, i).trim();
      if (item) items.push(item);
      start = i + 1;
    }
  }
  return items.flatMap((item) => expandUseTree(item, base));
}

/** The inline modules (`mod tests { … }`) of a source: [{ name, start, end }] by offsets. */
function inlineModules(src) {
  const out = [];
  for (const m of src.matchAll(/\bmod\s+([A-Za-z_]\w*)\s*\{/g)) {
    let depth = 0;
    let i = m.index + m[0].length - 1;
    for (; i < src.length; i++) {
      if (src[i] === '{') depth++;
      else if (src[i] === '}' && --depth === 0) break;
    }
    out.push({ name: m[1], start: m.index, end: i });
  }
  return out;
}

/** The inline modules enclosing an offset, outermost first. */
const enclosing = (inline, offset) => inline.filter((b) => b.start < offset && offset < b.end).map((b) => b.name);

/** The use declarations of a source (comments stripped): { segs, name, pub, inner }. */
function useDeclarations(src, inline) {
  const out = [];
  for (const m of src.matchAll(/(?:^|[;{}\n])\s*(pub(?:\([^)]*\))?\s+)?use\s+([^;]+);/g)) {
    const inner = enclosing(inline, m.index + m[0].length - 1);
    for (const [segs, name] of expandUseTree(m[2])) out.push({ segs, name, pub: Boolean(m[1]), inner });
  }
  return out;
}

/** The child modules a source declares (`mod x;` or `mod x { … }`). */
function childModules(src) {
  return new Set([...src.matchAll(/\bmod\s+([A-Za-z_]\w*)\s*[;{]/g)].map((m) => m[1]));
}

/**
 * The dependency graph of a crate: `sources` maps a path relative to src/ (`lib.rs`,
 * `model/params.rs`) to its text. Returns Map<file, Set<file>>.
 */
export function dependencyGraph(sources) {
  const files = Object.keys(sources);
  const byModule = new Map(files.map((f) => [modulePath(f).join('::'), f]));
  const info = new Map(
    files.map((f) => {
      const src = stripRust(sources[f]);
      const inline = inlineModules(src);
      return [f, { src, inline, uses: useDeclarations(src, inline), children: childModules(src) }];
    }),
  );

  /**
   * Resolves `segs`, named in `file` inside its inline modules `inner`, to the file that defines
   * it, or null outside the crate (or inside the same file's inline modules).
   */
  const resolve = (file, segs, inner = [], seen = new Set()) => {
    const here = [...modulePath(file), ...inner];
    let module;
    let rest;
    if (segs[0] === 'crate') [module, rest] = [[], segs.slice(1)];
    else if (segs[0] === 'self') [module, rest] = [here, segs.slice(1)];
    else if (segs[0] === 'super') {
      module = [...here];
      let i = 0;
      while (segs[i] === 'super') {
        module.pop();
        i++;
      }
      rest = segs.slice(i);
    } else if (info.get(file).children.has(segs[0]) && inner.length === 0) [module, rest] = [here, segs];
    else return null; // another crate (std, nalgebra, …)
    for (let i = 0; i < rest.length; i++) {
      const next = [...module, rest[i]];
      if (byModule.has(next.join('::'))) {
        module = next;
        continue;
      }
      // An item of `module`: defined there, or re-exported from elsewhere.
      const owner = byModule.get(module.join('::'));
      if (!owner) return null;
      const key = `${owner}#${rest[i]}`;
      if (seen.has(key)) return owner;
      seen.add(key);
      const reexport = info.get(owner).uses.find((u) => u.pub && u.name === rest[i]);
      return reexport ? resolve(owner, reexport.segs, reexport.inner, seen) ?? owner : owner;
    }
    return byModule.get(module.join('::')) ?? null;
  };

  const graph = new Map(files.map((f) => [f, new Set()]));
  for (const f of files) {
    const { src, uses, inline } = info.get(f);
    const paths = uses.map((u) => [u.segs, u.inner]);
    for (const m of src.matchAll(/\b(?:crate|super|self)(?:::[A-Za-z_]\w*)+/g)) {
      paths.push([m[0].split('::'), enclosing(inline, m.index)]);
    }
    for (const [segs, inner] of paths) {
      if (segs[segs.length - 1] === '*') segs.pop();
      const target = resolve(f, segs, inner);
      if (target && target !== f) graph.get(f).add(target);
    }
  }
  return graph;
}

/** A cycle in the graph as a list of files (first = last), or null when there is none. */
export function findCycle(graph) {
  const state = new Map(); // undefined: unseen, 1: on the stack, 2: done
  const stack = [];
  const visit = (f) => {
    state.set(f, 1);
    stack.push(f);
    for (const g of graph.get(f) ?? []) {
      if (state.get(g) === 1) return [...stack.slice(stack.indexOf(g)), g];
      if (!state.has(g)) {
        const found = visit(g);
        if (found) return found;
      }
    }
    stack.pop();
    state.set(f, 2);
    return null;
  };
  for (const f of graph.keys()) {
    if (!state.has(f)) {
      const found = visit(f);
      if (found) return found;
    }
  }
  return null;
}
