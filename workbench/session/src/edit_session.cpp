#include "bifa/workbench/edit_session.h"

#include <chrono>

namespace bifa::workbench {
namespace {

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

bool superseded(std::uint64_t generation, const std::atomic<std::uint64_t>* latest) {
  return latest && latest->load(std::memory_order_acquire) > generation;
}

}  // namespace

EditSession::EditSession(inference::RulePack rules, brush::ProfileSet profiles, engine::Analyzer analyzer)
    : m_rules(std::move(rules)), m_profiles(std::move(profiles)), m_analyzer(std::move(analyzer)) {}

Refresh EditSession::refresh(const grids::Grid& grid, const engine::CharacterTraces& traces,
                             std::uint64_t generation, const std::atomic<std::uint64_t>* latest) {
  Refresh out;
  out.generation = generation;
  const auto cancelled = [&] {
    out.cancelled = superseded(generation, latest);
    return out.cancelled;
  };
  if (cancelled()) return out;

  if (!m_lastGrid || *m_lastGrid != grid || !m_pipeline) {
    // The whole grid is recompiled: CLIPS has no cheaper way to change one
    // rule's conditions, and the Yan grid compiles in a few milliseconds.
    auto start = std::chrono::steady_clock::now();
    pipeline::Style style;
    style.name = m_rules.name;
    style.rules = m_rules;
    style.rules.grid = grid;
    style.profiles = m_profiles;
    pipeline::PipelineBuild build = pipeline::Pipeline::create(std::move(style), m_analyzer);
    m_pipeline = std::move(build.pipeline);
    m_compileDiagnostics = std::move(build.diagnostics);
    m_lastGrid.reset();  // set only once the report matches it
    out.times.compile = msSince(start);
    if (cancelled()) return out;

    start = std::chrono::steady_clock::now();
    m_report = validation::validateGrid(grid);
    m_lastGrid = grid;
    out.gridChanged = true;
    out.times.validate = msSince(start);
  }
  out.compiled = m_pipeline && m_pipeline->hasRules();
  out.diagnostics = m_compileDiagnostics;
  out.report = m_report;
  if (!m_pipeline || traces.strokes.empty() || cancelled()) return out;

  auto start = std::chrono::steady_clock::now();
  out.styled = m_pipeline->style(traces);
  out.times.style = msSince(start);
  if (cancelled()) {
    out.styled.reset();
    return out;
  }
  start = std::chrono::steady_clock::now();
  pipeline::Rendered rendered = pipeline::renderStyled(*out.styled, m_profiles, 400, /*withSvg=*/false);
  out.times.render = msSince(start);
  out.result = std::move(rendered.image);
  out.diagnostics.insert(out.diagnostics.end(), out.styled->diagnostics.begin(), out.styled->diagnostics.end());
  out.diagnostics.insert(out.diagnostics.end(), rendered.diagnostics.begin(), rendered.diagnostics.end());
  return out;
}

}  // namespace bifa::workbench
