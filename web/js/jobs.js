// Background jobs in workers, one worker per lane ('analysis', 'map', 'pade'): a new job on a
// busy lane cancels the running one (its worker is terminated and a fresh one started from the
// compiled module), so the newest request always wins and the page's thread never waits.

let wasmModule = null;
const lanes = new Map(); // lane → { worker, busy: job | null }
let nextId = 1;

/** Sets the compiled module the workers instantiate. */
export function setModule(module) {
  wasmModule = module;
}

function spawn() {
  const worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
  worker.postMessage({ type: 'init', module: wasmModule });
  return worker;
}

function lane(name) {
  if (!lanes.has(name)) lanes.set(name, { worker: spawn(), busy: null });
  return lanes.get(name);
}

/** Cancels the job running on `name`, if any. */
export function cancel(name) {
  const l = lanes.get(name);
  if (!l?.busy) return;
  l.worker.terminate();
  l.busy.reject(Object.assign(new Error('cancelled'), { cancelled: true }));
  l.busy = null;
  l.worker = spawn();
}

/** True while a job runs on `name`. */
export function busy(name) {
  return Boolean(lanes.get(name)?.busy);
}

/**
 * Runs job `kind` with `args` on lane `name`; `onProgress(message)` sees each progress message.
 * Resolves with the result message; rejects with the worker's error, or `cancelled`.
 */
export function run(name, kind, args, onProgress = () => {}) {
  cancel(name);
  const l = lane(name);
  const id = nextId++;
  return new Promise((resolve, reject) => {
    l.busy = { id, reject };
    l.worker.onmessage = (e) => {
      const m = e.data;
      if (m.id !== id) return;
      if (m.type === 'progress') { onProgress(m); return; }
      l.busy = null;
      if (m.type === 'result') resolve(m);
      else reject(new Error(m.message));
    };
    l.worker.onerror = (e) => {
      l.busy = null;
      reject(new Error(e.message || 'the worker failed'));
    };
    l.worker.postMessage({ type: 'run', id, kind, args });
  });
}
