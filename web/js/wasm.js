// Loads the WASM module once for the page and for its workers. trunk writes the wasm-bindgen
// glue and the module next to index.html under fixed names (Trunk.toml: filehash = false,
// inject_scripts = false), so this file imports the glue itself: no inline script is needed and
// the Content-Security-Policy can forbid them. The compiled WebAssembly.Module is handed to each
// worker, which instantiates it without fetching or compiling again.

import init, * as bindings from '../truckride-web.js';

const WASM_URL = new URL('../truckride-web_bg.wasm', import.meta.url);

/** { bindings, module }: the page's bindings, initialised, and the compiled module. */
export async function loadWasm() {
  const response = await fetch(WASM_URL);
  if (!response.ok) throw new Error(`the model (${WASM_URL.pathname}) could not be loaded: HTTP ${response.status}`);
  const module = await WebAssembly.compile(await response.arrayBuffer());
  await init({ module_or_path: module });
  return { bindings, module };
}
