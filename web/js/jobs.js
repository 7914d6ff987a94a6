// One view of a job record, whatever optional parts the server sends: id, state, progress 0-1,
// tbar, kind, aero model, timestamps, error.
export const FINAL_STATES = new Set(['succeeded', 'failed', 'canceled']);

function num(x) { return typeof x === 'number' && Number.isFinite(x) ? x : null; }

export function jobView(j) {
  const job = j && j.job && typeof j.job === 'object' ? { ...j, ...j.job } : (j || {});
  const p = job.progress;
  let progress = num(p);
  let tbar = num(job.tbar);
  let iteration = num(job.iteration);
  let stage = '';
  if (p && typeof p === 'object') {
    stage = typeof p.stage === 'string' ? p.stage : '';
    progress = num(p.fraction) ?? num(p.value) ?? num(p.progress);
    tbar = tbar ?? num(p.tbar);
    iteration = iteration ?? num(p.iteration);
  }
  const doc = job.case || job.request || {};
  const err = job.error;
  return {
    id: String(job.id ?? job.job_id ?? ''),
    state: job.state || job.status || 'queued',
    progress,
    tbar,
    iteration,
    stage,
    kind: job.kind || doc.kind || '',
    aero: doc.flow?.aero_model || '',
    preset: job.preset || '',
    cached: Boolean(job.cached),
    label: typeof job.label === 'string' ? job.label : '',
    created: job.created_at || job.submitted_at || job.created || null,
    error: typeof err === 'string' ? err : (err && (err.message || err.detail || err.kind)) || '',
  };
}
