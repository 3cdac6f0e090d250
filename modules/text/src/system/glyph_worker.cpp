// The glyph worker (meshtext/text_system.h, "Glyph building"): a thread of the text system's
// own that builds the glyphs a frame's budget leaves over, with FreeType faces of its own
// (reopenFont), while the engine's thread prepares and records frames. It never touches the
// tables: prepareText installs what it finished (installGlyph), so the tables, the slots'
// states and the GPU uploads stay on the system's thread.
#include <utility>

#include "text_system_state.h"

namespace meshtext {

namespace {

// One glyph on the worker's thread: its own face of the slot's font, made on first use.
Expected<GlyphletMesh> buildOnWorker(GlyphWorker& w, const GlyphJob& job) {
  auto it = w.faces.find(job.face);
  if (it == w.faces.end()) {
    Expected<Font> own = reopenFont(job.slot->font);  // reads only the bytes, which never change
    if (!own) return Error{own.error()};
    it = w.faces.emplace(job.face, std::move(*own)).first;
  }
  Expected<GlyphletMesh> glyph = buildSlotGlyph(it->second, job.options, job.darken, job.id);
  if (glyph && job.areaGrid) {  // off the frame's thread, which then only copies it
    const auto words = cellAreas(glyph->boundary, glyphBounds(*glyph));
    glyph->areaGrid.assign(words.begin(), words.end());
  }
  return glyph;
}

void workerLoop(GlyphWorker& w) {
  std::unique_lock lock(w.mutex);
  for (;;) {
    w.wake.wait(lock, [&] { return w.stop || !w.jobs.empty(); });
    if (w.stop) return;
    const GlyphJob job = w.jobs.front();
    w.jobs.pop_front();
    lock.unlock();
    Expected<GlyphletMesh> glyph = buildOnWorker(w, job);
    lock.lock();
    w.done.push_back({job.slot, job.id, std::move(glyph)});
  }
}

}  // namespace

void startGlyphWorker(TextSystem& sys) {
  sys.worker = std::make_unique<GlyphWorker>();
  GlyphWorker& w = *sys.worker;
  w.thread = std::thread([&w] { workerLoop(w); });
}

GlyphWorker::~GlyphWorker() {
  if (!thread.joinable()) return;
  {
    std::lock_guard lock(mutex);
    stop = true;  // the glyph being built is finished first; queued ones are dropped
  }
  wake.notify_one();
  thread.join();
}

void queueGlyph(TextSystem& sys, FontSlot& slot, uint32_t id) {
  GlyphWorker& w = *sys.worker;
  slot.state[id] = kGlyphWaiting;
  {
    std::lock_guard lock(w.mutex);
    // The slot's font and options never change after it is made: the worker reads them.
    w.jobs.push_back({&slot, slot.font.face.get(), slot.options, slot.darken, id, sys.tables.areaGrids});
  }
  w.queued++;
  w.wake.notify_one();
}

void collectWorkerGlyphs(TextSystem& sys) {
  if (!sys.worker) return;
  GlyphWorker& w = *sys.worker;
  {
    std::lock_guard lock(w.mutex);
    w.installing.swap(w.done);
  }
  for (const GlyphResult& r : w.installing) {
    w.queued--;
    // Built meanwhile by prewarm (the slot's own thread): the worker's copy is dropped.
    if (r.slot->state[r.id] != kGlyphWaiting) continue;
    r.slot->state[r.id] = kGlyphNotBuilt;
    sys.stats.glyphsFromWorker += installGlyph(sys.tables, *r.slot, r.id, r.glyph, &sys.glyphErrors);
  }
  w.installing.clear();
}

}  // namespace meshtext
