// GPU glyph tables on the device: the four tables of docs/DESIGN.md §3 in device-local storage
// buffers, grown by doubling and filled with what the CPU tables (glyph_tables.cpp) gained.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>

#include "meshtext/renderer.h"

namespace meshtext {

namespace {

constexpr VkBufferUsageFlags kTableUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                           VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT |
                                           VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;

// Makes `buffer` hold at least `need` bytes: a new buffer twice as large (or more) filled by a
// GPU copy of the `uploaded` bytes already there. The new buffer is created before anything
// changes, so out of memory (VulkanError) leaves the old one, and all it held, in place.
void growTable(const Context& ctx, Buffer& buffer, size_t uploaded, size_t need, const char* name) {
  if (need <= buffer.size) return;
  Buffer grown = createBuffer(ctx, std::max<VkDeviceSize>({need, buffer.size * 2, 4096}), kTableUsage,
                              MemoryUse::DeviceLocal, name);
  if (buffer.buffer) {
    try {
      // Frames in flight may read the old buffer.
      VK_CHECK_CTX(ctx, ctx.vk.QueueWaitIdle(ctx.queue), std::string("growing ") + name);
      submitOneShot(ctx, [&](VkCommandBuffer cmd) {
        VkBufferCopy copy{0, 0, VkDeviceSize(uploaded)};
        if (copy.size) ctx.vk.CmdCopyBuffer(cmd, buffer.buffer, grown.buffer, 1, &copy);
      });
    } catch (...) {
      destroyBuffer(ctx, grown);
      throw;
    }
    destroyBuffer(ctx, buffer);
  }
  buffer = grown;
}

// Uploads the elements past `uploaded` (bytes) and counts them as uploaded once they are
// there: the one place the typed tables become bytes.
template <class T>
void uploadTail(const Context& ctx, const Buffer& buffer, size_t& uploaded, const std::vector<T>& table) {
  const size_t bytes = table.size() * sizeof(T);
  if (bytes == uploaded) return;
  uploadToBuffer(ctx, buffer, uploaded, reinterpret_cast<const uint8_t*>(table.data()) + uploaded, bytes - uploaded);
  uploaded = bytes;
}

// One table as recordGlyphTableUploads walks them: its buffer, what the GPU has, what the CPU
// has, the bytes.
struct TableRef {
  Buffer* buffer;
  size_t* uploaded;
  size_t need;
  const uint8_t* data;
  const char* name;
};

template <class T>
TableRef tableRef(Buffer& buffer, size_t& uploaded, const std::vector<T>& table, const char* name) {
  return {&buffer, &uploaded, table.size() * sizeof(T), reinterpret_cast<const uint8_t*>(table.data()), name};
}

std::array<TableRef, 8> tableRefs(GpuGlyphTables& g, const GlyphTables& t) {
  std::array<TableRef, 8> refs = {tableRef(g.glyphlets, g.uploaded.glyphlets, t.glyphlets, "the glyphlet table"),
                                  tableRef(g.vertices, g.uploaded.vertices, t.vertices, "the glyph vertex table"),
                                  tableRef(g.triangles, g.uploaded.triangles, t.triangles, "the glyph triangle table"),
                                  tableRef(g.bands, g.uploaded.bands, t.bands, "the glyph band table"),
                                  tableRef(g.curves, g.uploaded.curves, t.curves, "the glyph curve table"),
                                  tableRef(g.paints, g.uploaded.paints, t.paints, "the paint table"),
                                  tableRef(g.paintStops, g.uploaded.paintStops, t.paintStops, "the paint stop table"),
                                  tableRef(g.entries, g.uploaded.entries, t.entries, "the glyph entry table")};
  if (!g.analytic) refs[3].need = refs[4].need = 0;  // bands and curves stay on the CPU
  return refs;
}

// Both renderers' readers (the mesh stages only where the device has them: a stage the device
// was not created with is invalid in a barrier).
VkPipelineStageFlags2 textReadStages(const Context& ctx) {
  const VkPipelineStageFlags2 mesh =
      ctx.features.meshShader ? VK_PIPELINE_STAGE_2_TASK_SHADER_BIT_EXT | VK_PIPELINE_STAGE_2_MESH_SHADER_BIT_EXT : 0;
  return mesh | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
         VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
}

VkDeviceSize align16(size_t bytes) { return (VkDeviceSize(bytes) + 15) & ~VkDeviceSize(15); }

// The grown buffers of the tables that outgrow theirs (empty where one fits), all created
// before any is used: out of memory leaves none behind.
std::array<Buffer, 8> growBuffers(const Context& ctx, const std::array<TableRef, 8>& refs) {
  std::array<Buffer, 8> grown{};
  try {
    for (size_t i = 0; i < refs.size(); ++i)
      if (refs[i].need > refs[i].buffer->size)
        grown[i] = createBuffer(ctx, std::max<VkDeviceSize>({refs[i].need, refs[i].buffer->size * 2, 4096}),
                                kTableUsage, MemoryUse::DeviceLocal, refs[i].name);
  } catch (...) {
    for (Buffer& b : grown) destroyBuffer(ctx, b);
    throw;
  }
  return grown;
}

// Copies what each old buffer holds into its grown one and retires the old (the frame's
// commands before this copy may still read it). True when any grew.
bool recordGrowth(const Context& ctx, VkCommandBuffer cmd, const FrameUpload& upload,
                  const std::array<TableRef, 8>& refs, std::array<Buffer, 8>& grown) {
  bool any = false;
  for (size_t i = 0; i < refs.size(); ++i) {
    if (!grown[i].buffer) continue;
    Buffer& old = *refs[i].buffer;
    const VkBufferCopy copy{0, 0, VkDeviceSize(*refs[i].uploaded)};
    if (old.buffer && copy.size) ctx.vk.CmdCopyBuffer(cmd, old.buffer, grown[i].buffer, 1, &copy);
    if (old.buffer) retireBuffer(upload, old);
    old = grown[i];
    any = true;
  }
  return any;
}

// Compacted tables (another generation): all of them into new buffers of their size, the old
// ones retired to the frame (frames in flight read them). Nothing changes until every buffer
// and the staging memory exist.
void recordFreshGlyphTables(const Context& ctx, VkCommandBuffer cmd, const FrameUpload& upload, GpuGlyphTables& g,
                            GlyphTables& t) {
  const std::array<TableRef, 8> refs = tableRefs(g, t);
  VkDeviceSize staging = 0;
  for (const TableRef& r : refs) staging += align16(r.need);
  const UploadSlice slice = allocateUpload(ctx, upload, std::max<VkDeviceSize>(staging, 16), 16);
  std::array<Buffer, 8> fresh{};
  try {
    for (size_t i = 0; i < refs.size(); ++i)
      fresh[i] = createBuffer(ctx, std::max<VkDeviceSize>(refs[i].need, 4096), kTableUsage, MemoryUse::DeviceLocal,
                              refs[i].name);
  } catch (...) {
    for (Buffer& b : fresh) destroyBuffer(ctx, b);
    throw;
  }
  VkDeviceSize offset = 0;
  for (size_t i = 0; i < refs.size(); ++i) {
    const TableRef& r = refs[i];
    if (r.buffer->buffer) retireBuffer(upload, *r.buffer);
    *r.buffer = fresh[i];
    if (r.need) {
      std::memcpy(static_cast<uint8_t*>(slice.data) + offset, r.data, r.need);
      const VkBufferCopy copy{slice.offset + offset, 0, r.need};
      ctx.vk.CmdCopyBuffer(cmd, slice.buffer, r.buffer->buffer, 1, &copy);
    }
    offset += align16(r.need);
    *r.uploaded = r.need;
  }
  t.dirtyBegin = SIZE_MAX;
  t.dirtyEnd = 0;
  g.generation = t.generation;
  memoryBarrier(ctx, cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, textReadStages(ctx),
                VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
}

}  // namespace

void recordGlyphTableUploads(const Context& ctx, VkCommandBuffer cmd, const FrameUpload& upload, GpuGlyphTables& g,
                             GlyphTables& t) {
  if (g.generation != t.generation) return recordFreshGlyphTables(ctx, cmd, upload, g, t);
  const std::array<TableRef, 8> refs = tableRefs(g, t);
  constexpr size_t kEntry = sizeof(gpu::GpuGlyphEntry);
  // Entries rewritten in place within what the GPU already has (the tail covers the rest).
  size_t dirtyBegin = 0, dirtyEnd = 0;
  if (t.dirtyBegin < t.dirtyEnd && t.dirtyBegin * kEntry < g.uploaded.entries)
    dirtyBegin = t.dirtyBegin * kEntry, dirtyEnd = std::min(t.dirtyEnd * kEntry, g.uploaded.entries);
  VkDeviceSize staging = align16(dirtyEnd - dirtyBegin);
  for (const TableRef& r : refs) staging += align16(r.need - *r.uploaded);
  if (staging == 0) {
    t.dirtyBegin = SIZE_MAX;
    t.dirtyEnd = 0;
    return;
  }
  // Everything that can fail comes first, before anything is recorded or changed.
  const UploadSlice slice = allocateUpload(ctx, upload, staging, 16);
  std::array<Buffer, 8> grown = growBuffers(ctx, refs);

  // Earlier frames' shader reads (entries are rewritten in place) and earlier copies into the
  // tables (read by the growth copies) come before these copies: a barrier's first scope
  // holds every command earlier in submission order on the queue (Vulkan spec,
  // "Execution and Memory Dependencies").
  memoryBarrier(ctx, cmd, textReadStages(ctx) | VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT);
  if (recordGrowth(ctx, cmd, upload, refs, grown))  // rewritten entries land after the copy of the old ones
    memoryBarrier(ctx, cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_TRANSFER_WRITE_BIT);
  VkDeviceSize offset = 0;
  auto put = [&](const Buffer& dst, size_t dstOffset, const uint8_t* bytes, size_t size) {
    if (size == 0) return;
    std::memcpy(static_cast<uint8_t*>(slice.data) + offset, bytes, size);
    const VkBufferCopy copy{slice.offset + offset, dstOffset, size};
    ctx.vk.CmdCopyBuffer(cmd, slice.buffer, dst.buffer, 1, &copy);
    offset += align16(size);
  };
  for (const TableRef& r : refs) {
    put(*r.buffer, *r.uploaded, r.data + *r.uploaded, r.need - *r.uploaded);
    *r.uploaded = r.need;
  }
  put(g.entries, dirtyBegin, reinterpret_cast<const uint8_t*>(t.entries.data()) + dirtyBegin, dirtyEnd - dirtyBegin);
  t.dirtyBegin = SIZE_MAX;
  t.dirtyEnd = 0;
  memoryBarrier(ctx, cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, textReadStages(ctx),
                VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
}

void syncGlyphTables(const Context& ctx, GpuGlyphTables& g, GlyphTables& t) {
  // Out of memory or device loss part way leaves the GPU tables consistent: all grow
  // first, then the glyph data goes up, and the entries last, since only an entry makes new
  // data reachable. What was not uploaded stays pending for the next call.
  if (g.generation != t.generation) {  // compacted: everything again, into buffers of its size
    VK_CHECK_CTX(ctx, ctx.vk.QueueWaitIdle(ctx.queue), "replacing compacted glyph tables");
    for (Buffer* b :
         {&g.entries, &g.glyphlets, &g.vertices, &g.triangles, &g.bands, &g.curves, &g.paints, &g.paintStops})
      destroyBuffer(ctx, *b);
    g.uploaded = {};
    g.generation = t.generation;
  }
  GlyphTablesSize need = glyphTablesSize(t);
  if (!g.analytic) need.bands = need.curves = 0;  // they stay on the CPU (GpuGlyphTables::analytic)
  growTable(ctx, g.entries, g.uploaded.entries, need.entries, "the glyph entry table");
  growTable(ctx, g.glyphlets, g.uploaded.glyphlets, need.glyphlets, "the glyphlet table");
  growTable(ctx, g.vertices, g.uploaded.vertices, need.vertices, "the glyph vertex table");
  growTable(ctx, g.triangles, g.uploaded.triangles, need.triangles, "the glyph triangle table");
  growTable(ctx, g.bands, g.uploaded.bands, need.bands, "the glyph band table");
  growTable(ctx, g.curves, g.uploaded.curves, need.curves, "the glyph curve table");
  growTable(ctx, g.paints, g.uploaded.paints, need.paints, "the paint table");
  growTable(ctx, g.paintStops, g.uploaded.paintStops, need.paintStops, "the paint stop table");
  uploadTail(ctx, g.glyphlets, g.uploaded.glyphlets, t.glyphlets);
  uploadTail(ctx, g.vertices, g.uploaded.vertices, t.vertices);
  uploadTail(ctx, g.triangles, g.uploaded.triangles, t.triangles);
  if (g.analytic) {
    uploadTail(ctx, g.bands, g.uploaded.bands, t.bands);
    uploadTail(ctx, g.curves, g.uploaded.curves, t.curves);
  }
  uploadTail(ctx, g.paints, g.uploaded.paints, t.paints);
  uploadTail(ctx, g.paintStops, g.uploaded.paintStops, t.paintStops);
  // Entries rewritten in place within what the GPU already has.
  constexpr size_t kEntry = sizeof(gpu::GpuGlyphEntry);
  if (t.dirtyBegin < t.dirtyEnd && t.dirtyBegin * kEntry < g.uploaded.entries) {
    const size_t begin = t.dirtyBegin * kEntry, end = std::min(t.dirtyEnd * kEntry, g.uploaded.entries);
    VK_CHECK_CTX(ctx, ctx.vk.QueueWaitIdle(ctx.queue), "updating glyph entries");  // frames in flight read them
    uploadToBuffer(ctx, g.entries, begin, reinterpret_cast<const uint8_t*>(t.entries.data()) + begin, end - begin);
  }
  t.dirtyBegin = SIZE_MAX;
  t.dirtyEnd = 0;
  uploadTail(ctx, g.entries, g.uploaded.entries, t.entries);
}

void destroyGpuGlyphTables(const Context& ctx, GpuGlyphTables& g) {
  destroyBuffer(ctx, g.entries);
  destroyBuffer(ctx, g.glyphlets);
  destroyBuffer(ctx, g.vertices);
  destroyBuffer(ctx, g.triangles);
  destroyBuffer(ctx, g.bands);
  destroyBuffer(ctx, g.curves);
  destroyBuffer(ctx, g.paints);
  destroyBuffer(ctx, g.paintStops);
  g = GpuGlyphTables{};
}

}  // namespace meshtext
