// Every kind of event graspd announces (docs/api.md, "Every kind of event"), by name, so that the GUI compares no
// string literals. The session's kinds are listed in core/daemon/include/grasp/daemon/session_events.hpp, and
// core/daemon/tests/session_events_test.cpp holds this table equal to that list; `log` is the event hub's own.
export const EVENT = Object.freeze({
  ready: 'ready',
  resumed: 'resumed',
  tool_connected: 'tool_connected',
  tool_lost: 'tool_lost',
  tool_state: 'tool_state',
  tool_refused: 'tool_refused',
  tool_test: 'tool_test',
  tool_configured: 'tool_configured',
  save_requested: 'save_requested',
  grasp_taught: 'grasp_taught',
  save_refused: 'save_refused',
  grasp_removed: 'grasp_removed',
  cancel_refused: 'cancel_refused',
  answer_resent: 'answer_resent',
  answer_recovered: 'answer_recovered',
  answer_lost: 'answer_lost',
  export_failed: 'export_failed',
  export_recovered: 'export_recovered',
  journal_problem: 'journal_problem',
  log: 'log',
});
