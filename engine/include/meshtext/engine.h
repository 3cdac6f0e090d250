// meshtext engine — Vulkan context, buffers, render targets, frames in flight, GPU timing,
// pipelines, PNG capture. The engine knows nothing of text (docs/DESIGN.md §5).
//
// Conventions: plain structs and free functions (docs/CONTRIBUTING.md §1); every function that takes a
// Context calls Vulkan through ctx.vk. Sizes are in bytes, image sizes in pixels.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "meshtext/vk_functions.h"

namespace meshtext {

// ---- Results for input the user controls (docs/CONTRIBUTING.md §6 second tier) --------------

struct Error {
  std::string message;
};

template <class T>
class [[nodiscard]] Expected {
 public:
  Expected(T value) : v_(std::move(value)) {}
  Expected(Error error) : v_(std::move(error)) {}
  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() { return std::get<0>(v_); }
  const T& value() const { return std::get<0>(v_); }
  T& operator*() { return value(); }
  T* operator->() { return &value(); }
  const std::string& error() const { return std::get<1>(v_).message; }

 private:
  std::variant<T, Error> v_;
};

struct Ok {};
using Status = Expected<Ok>;

// ---- Context --------------------------------------------------------------------------------

// Validation messages seen by the debug messenger. Tests fail on any message not in the
// suppression list (engine/src/context.cpp, one entry per VUID with its reason).
struct ValidationLog {
  uint32_t count = 0;                 // warnings + errors not suppressed
  uint32_t suppressed = 0;            // messages matched by the suppression list
  std::vector<std::string> messages;  // the first few, for the failure report
  bool print = true;                  // echo each message to stderr as it arrives
};

// ---- Allocators (engine/src/resources.cpp) ----------------------------------------------------
//
// Every buffer and image meshtext creates takes its device memory from the context's
// MemoryAllocator: the engine's (ContextOptions / ExternalVulkan::memoryAllocator), or, when
// none is given, meshtext's own, which makes one vkAllocateMemory per resource. Every Vulkan
// object meshtext creates or destroys passes Context::hostAllocator (VkAllocationCallbacks,
// null: the driver's) to vkCreate* / vkDestroy* / vkAllocateMemory / vkFreeMemory; with
// wrapContext, objects of the engine are never created or destroyed by meshtext.

struct Context;
namespace detail {
struct MemoryCounters {
  std::atomic<uint64_t> liveBytes{0}, peakBytes{0}, allocations{0}, frees{0};
};
}  // namespace detail

// What meshtext asks for, once per buffer or image.
struct MemoryRequest {
  // size, alignment and memoryTypeBits. For `mapped` requests meshtext has already raised the
  // alignment and size to multiples of nonCoherentAtomSize, so a block that honours them can
  // be flushed on its own.
  VkMemoryRequirements requirements{};
  VkMemoryPropertyFlags required = 0;   // the memory type must have all of these
  VkMemoryPropertyFlags preferred = 0;  // and, where one has them, these
  bool deviceAddress = false;           // the memory needs VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT
  bool mapped = false;                  // host-visible: the block comes back mapped
  bool image = false;                   // for an image (bufferImageGranularity), else a buffer
  const char* purpose = "a buffer";     // for messages: "the glyph vertex table", ...
};

// Where a resource lives: `size` bytes at `offset` of `memory`.
struct MemoryBlock {
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize offset = 0;
  VkDeviceSize size = 0;
  VkMemoryPropertyFlags flags = 0;  // the property flags of the memory's type
  void* mapped = nullptr;           // host address of `offset`, for `mapped` requests
  uint64_t handle = 0;              // the allocator's own (a suballocation's id, ...)
};

// The engine's device-memory allocator. allocate returns a block that satisfies the request
// (memory.memoryTypeBits, alignment, size, required flags, device address, mapped) or throws
// (VulkanError for out-of-memory, so meshtext's callers see the same errors as with its own);
// free gets back exactly what allocate returned, after the resource is destroyed. meshtext calls
// both from the threads that create and destroy its resources (the frame thread: the text
// system's worker builds glyphs on the CPU only).
class MemoryAllocator {
 public:
  virtual ~MemoryAllocator() = default;
  virtual MemoryBlock allocate(const Context& ctx, const MemoryRequest& request) = 0;
  virtual void free(const Context& ctx, const MemoryBlock& block) = 0;
};

// The memory type index of `typeBits` with all of `required` (and `preferred` where a type has
// them); throws VulkanError (VK_ERROR_OUT_OF_DEVICE_MEMORY) when none fits. For allocators.
uint32_t findMemoryType(const Context& ctx, uint32_t typeBits, VkMemoryPropertyFlags required,
                        VkMemoryPropertyFlags preferred);

// Device memory meshtext holds through the context's allocator (either one), counted by
// meshtext itself: what it asked for, not what an allocator rounded it up to.
struct MemoryStats {
  uint64_t liveBytes = 0, peakBytes = 0;
  uint64_t allocations = 0, frees = 0;  // since the context was made
};
MemoryStats memoryStats(const Context& ctx);

struct ContextOptions {
  bool validation = false;         // VK_LAYER_KHRONOS_validation + debug messenger
  std::string deviceName;          // substring of the device name; empty: $MESHTEXT_DEVICE,
                                   // else the first discrete GPU, else the first that fits
  bool enableBarycentrics = true;  // use VK_KHR_fragment_shader_barycentric when present
  // Use VK_EXT_mesh_shader when present. false: the device is made without it, as on a GPU
  // that lacks it (the text system then draws through its indirect vertex path).
  bool enableMeshShaders = true;
  std::vector<const char*> instanceExtensions;  // e.g. GLFW's surface extensions
  bool swapchain = false;                       // enable VK_KHR_swapchain on the device
  // The engine's allocators ("Allocators" below); null: meshtext's own. Not owned; they must
  // outlive the context.
  MemoryAllocator* memoryAllocator = nullptr;
  const VkAllocationCallbacks* hostAllocator = nullptr;
};

// Optional features and what the context turned on.
struct DeviceFeatures {
  bool meshShader = false;  // VK_EXT_mesh_shader enabled (mesh and task shaders)
  bool taskShader = false;
  bool meshShaderQueries = false;  // task/mesh invocation counts in pipeline statistics
  bool pipelineStatistics = false;
  bool barycentrics = false;  // VK_KHR_fragment_shader_barycentric enabled
  bool sampleRateShading = false;
  bool timestamps = false;  // graphics queue has timestampValidBits > 0
  bool swapchain = false;
  bool multiDrawIndirect = false;  // multiDrawIndirect + drawIndirectFirstInstance enabled
  bool drawIndirectCount = false;  // vkCmdDrawIndirectCount (Vulkan 1.2 feature drawIndirectCount)
  bool dynamicRendering = true;    // pipelines for vkCmdBeginRendering (else only for render passes)
};

struct DeviceLimits {
  uint32_t maxTaskWorkGroupInvocations = 0;
  uint32_t maxTaskWorkGroupCount[3] = {};
  uint32_t maxTaskWorkGroupTotalCount = 0;
  uint32_t maxTaskPayloadSize = 0;
  uint32_t maxMeshWorkGroupInvocations = 0;
  uint32_t maxMeshWorkGroupCount[3] = {};
  uint32_t maxMeshWorkGroupTotalCount = 0;
  uint32_t maxMeshOutputVertices = 0;
  uint32_t maxMeshOutputPrimitives = 0;
  uint32_t maxPreferredTaskWorkGroupInvocations = 0;
  uint32_t maxPreferredMeshWorkGroupInvocations = 0;
  bool prefersLocalInvocationVertexOutput = false;
  bool prefersLocalInvocationPrimitiveOutput = false;
  VkSampleCountFlags colorSampleCounts = 0;  // framebuffer colour & depth counts, and-ed
  float timestampPeriodNs = 0;
  VkDeviceSize maxStorageBufferRange = 0;
  uint32_t maxPushConstantsSize = 0;
  bool standardSampleLocations = false;
  uint32_t maxDrawIndirectCount = 1;  // commands per vkCmdDraw*Indirect
};

struct Context {
  VulkanFunctions vk;
  void* loader = nullptr;  // dlopen handle of libvulkan.so.1
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queueFamily = 0;
  VkPhysicalDeviceProperties properties{};
  VkPhysicalDeviceMemoryProperties memory{};
  std::string driverName;  // VkPhysicalDeviceDriverProperties driverName + driverInfo
  DeviceFeatures features;
  DeviceLimits limits;
  std::unique_ptr<ValidationLog> validation;     // non-null when validation is on
  VkCommandPool transientPool = VK_NULL_HANDLE;  // one-shot uploads
  // Empty while the device works; else the message of the first call that met
  // VK_ERROR_DEVICE_LOST. From then on frame calls throw at once instead of touching the
  // device, and teardown does not throw. Mutable: any call on a const Context& may be the
  // one that finds the loss.
  mutable std::string deviceLost;
  // True for a context made by wrapContext: instance, device and queue are the engine's, and
  // destroyContext releases only what meshtext created on them (the one-shot command pool).
  bool external = false;
  // The allocators of ContextOptions / ExternalVulkan (null: meshtext's own; "Allocators").
  MemoryAllocator* memoryAllocator = nullptr;
  const VkAllocationCallbacks* hostAllocator = nullptr;
  std::shared_ptr<detail::MemoryCounters> memoryCounters;  // memoryStats; made with the context
};

// Creates instance, device and queue. A missing loader, layer or a device with neither
// VK_EXT_mesh_shader nor multiDrawIndirect is an Error naming what is missing (and which
// devices were seen). A device without mesh shaders fits: DeviceFeatures::meshShader is false
// and the text system draws through its indirect vertex path (renderer.h, Renderer).
Expected<std::unique_ptr<Context>> createContext(const ContextOptions& options);
void destroyContext(Context& ctx);

// ---- Bring your own Vulkan (engine/src/external.cpp) ------------------------------------------
//
// An engine that has its own instance and device hands them to meshtext instead of letting
// createContext make new ones. meshtext then calls Vulkan through the engine's loader (every
// call still goes through Context::vk, filled from the two entry points below), allocates its
// buffers and pipelines on the engine's device, and never destroys the engine's objects.
//
// What the device must have been created with (checked on the engine's device, from
// `deviceInfo`, each missing one named in the Error):
//   - Vulkan 1.3: the physical device's apiVersion and `instanceApiVersion` >= 1.3 (meshtext
//     loads the core 1.3 entry points: vkCmdBeginRendering, vkCmdPipelineBarrier2, ...);
//   - the device extension VK_EXT_mesh_shader with meshShader and taskShader enabled, or
//     multiDrawIndirect with drawIndirectFirstInstance (VkPhysicalDeviceFeatures): without mesh
//     shaders the text system draws through its indirect vertex path (renderer.h, Renderer);
//   - synchronization2, maintenance4 (Vulkan13Features or the extension feature structs) and
//     bufferDeviceAddress (Vulkan12Features or VkPhysicalDeviceBufferDeviceAddressFeatures);
//   - a graphics queue family (`queueFamily`).
// Optional, used when enabled: dynamicRendering (without it the text pipeline needs
// TextPipelineDesc::renderPass: draws inside the engine's VkRenderPass), sampleRateShading (AntiAliasing::SampleShading needs it;
// createTextPipeline names it otherwise), VK_KHR_fragment_shader_barycentric with
// fragmentShaderBarycentric, pipelineStatisticsQuery and meshShaderQueries, multiDrawIndirect
// with drawIndirectFirstInstance (the indirect renderer), drawIndirectCount (Vulkan12Features:
// the indirect renderer's compacted command list).
//
// Threads: meshtext submits to `queue` only in the one-shot paths (uploadToBuffer,
// GlyphUploads::OneShot of the text system, destroy's waits); Vulkan requires those calls
// not to overlap the engine's own use of the queue (externally synchronized). A text system
// made with GlyphUploads::InCommandBuffer submits nothing while frames run.
struct ExternalVulkan {
  VkInstance instance = VK_NULL_HANDLE;
  uint32_t instanceApiVersion = 0;  // VkApplicationInfo::apiVersion the instance was created with
  VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;  // of queueFamily; meshtext's one-shot uploads go here
  uint32_t queueFamily = UINT32_MAX;
  // The engine's loader (libvulkan's, volk's, ...). getDeviceProcAddr may be null: then it is
  // taken from getInstanceProcAddr(instance, "vkGetDeviceProcAddr").
  PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr;
  PFN_vkGetDeviceProcAddr getDeviceProcAddr = nullptr;
  // What `device` was created with: its extension names, pEnabledFeatures and the feature
  // structs of its pNext chain. Vulkan cannot be asked which features a device has enabled,
  // so this is how meshtext checks them. Read during wrapContext only.
  const VkDeviceCreateInfo* deviceInfo = nullptr;
  // The engine's allocators ("Allocators"); null: meshtext's own. Not owned.
  MemoryAllocator* memoryAllocator = nullptr;
  const VkAllocationCallbacks* hostAllocator = nullptr;
};

// A Context on the engine's objects (Context::external). Error: a null handle or entry point
// (named by its field), or everything the device lacks, each by its Vulkan name
// ("VK_EXT_mesh_shader", "meshShader", "bufferDeviceAddress", "vkCmdDrawMeshTasksEXT", ...).
// Context::validation stays null: validation messages go to the engine's own messenger.
Expected<std::unique_ptr<Context>> wrapContext(const ExternalVulkan& external);
// Waits until the device has finished all its work, for teardown: never throws (a lost
// device answers at once with VK_ERROR_DEVICE_LOST, which is ignored). Destroy functions of
// objects frames may still use (the text system) call it first.
void waitIdleForTeardown(const Context& ctx);

// The runtime tier on a Context (VulkanError, vk_functions.h): as VK_CHECK_DOING, and a
// VK_ERROR_DEVICE_LOST is remembered in ctx.deviceLost before the throw.
#define VK_CHECK_CTX(ctx, call, doing)                                                           \
  do {                                                                                           \
    VkResult vk_check_result_ = (call);                                                          \
    if (vk_check_result_ < 0)                                                                    \
      ::meshtext::deviceCallFailed((ctx), #call, vk_check_result_, __FILE__, __LINE__, (doing)); \
  } while (0)
[[noreturn]] void deviceCallFailed(const Context& ctx, const char* call, VkResult result, const char* file, int line,
                                   const std::string& doing);
// Throws VulkanError(VK_ERROR_DEVICE_LOST) saying what cannot be done and naming the first
// loss, when the device is lost (no wait ever starts on a lost device).
[[noreturn]] void deviceLostError(const Context& ctx, const char* cannot);
inline void throwIfDeviceLost(const Context& ctx, const char* cannot) {
  if (!ctx.deviceLost.empty()) deviceLostError(ctx, cannot);
}

// One line per fact: device, driver, mesh/task limits, barycentrics, sample counts.
std::string describeDevice(const Context& ctx);

// ---- Buffers --------------------------------------------------------------------------------

enum class MemoryUse {
  DeviceLocal,  // filled by uploadToBuffer
  Upload,       // host-visible, coherent, persistently mapped (per-frame data)
  Readback,     // host-visible, cached when possible, persistently mapped
};

struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  MemoryBlock memory;  // from the context's MemoryAllocator
  VkDeviceSize size = 0;
  void* mapped = nullptr;
  VkDeviceAddress address = 0;  // when created with SHADER_DEVICE_ADDRESS usage
  bool coherent = true;
};

// `purpose` names the buffer in the message of a VulkanError (out of memory), e.g. "the glyph
// vertex table". On failure nothing is left allocated.
Buffer createBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use,
                    const char* purpose = "a buffer");
void destroyBuffer(const Context& ctx, Buffer& buffer);
// Copies bytes into a DeviceLocal buffer through a staging buffer and waits for the copy.
void uploadToBuffer(const Context& ctx, const Buffer& dst, VkDeviceSize dstOffset, const void* data, VkDeviceSize size);
// A DeviceLocal buffer holding `bytes` of `data` (at least 16 bytes, so empty tables still
// bind), filled by uploadToBuffer.
Buffer createBufferWithData(const Context& ctx, const void* data, VkDeviceSize bytes, VkBufferUsageFlags usage);
// Makes host writes of a mapped buffer visible to the device (no-op when coherent).
void flushBuffer(const Context& ctx, const Buffer& buffer, VkDeviceSize offset, VkDeviceSize size);
void invalidateBuffer(const Context& ctx, const Buffer& buffer);

// Runs `record` in a one-shot command buffer and waits for it.
template <class F>
void submitOneShot(const Context& ctx, F&& record);
VkCommandBuffer beginOneShot(const Context& ctx);
void endOneShot(const Context& ctx, VkCommandBuffer cmd);

// ---- Images and render targets --------------------------------------------------------------

struct Image {
  VkImage image = VK_NULL_HANDLE;
  MemoryBlock memory;  // from the context's MemoryAllocator
  VkImageView view = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;  // tracked by the functions below
  VkDeviceSize bytes = 0;                            // device memory it holds
};

// A 2D image with one mip level and its view (layout UNDEFINED).
Image createImage(const Context& ctx, uint32_t width, uint32_t height, VkFormat format, VkSampleCountFlagBits samples,
                  VkImageUsageFlags usage, VkImageAspectFlags aspect);
void destroyImage(const Context& ctx, Image& image);

struct RenderTargetDesc {
  uint32_t width = 0, height = 0;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_4_BIT;
  VkFormat colorFormat = VK_FORMAT_R8G8B8A8_UNORM;  // or R8G8B8A8_SRGB
  VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;      // VK_FORMAT_UNDEFINED: no depth
};

// Offscreen colour (MSAA) + depth, a single-sample resolve target and a readback buffer.
struct RenderTarget {
  RenderTargetDesc desc;
  Image color;    // samples = desc.samples
  Image resolve;  // single sample; == color's role when samples == 1 (color unused then)
  Image depth;
  Buffer readback;  // width * height * 4 bytes
};

// Checks the sample count against the device (Error names the counts it offers).
Expected<RenderTarget> createRenderTarget(const Context& ctx, const RenderTargetDesc& desc);
void destroyRenderTarget(const Context& ctx, RenderTarget& target);

struct ClearValues {
  float color[4] = {1, 1, 1, 1};  // in the target's colour space (linear for SRGB formats)
  float depth = 1.0f;
};
void beginRendering(const Context& ctx, VkCommandBuffer cmd, RenderTarget& target, const ClearValues& clear);
void endRendering(const Context& ctx, VkCommandBuffer cmd, RenderTarget& target);
// Copies the resolved image into target.readback (call after endRendering).
void recordReadback(const Context& ctx, VkCommandBuffer cmd, RenderTarget& target);
// RGBA8 rows, top row first, from target.readback (after the frame's fence).
std::vector<uint8_t> readPixels(const Context& ctx, const RenderTarget& target);

void imageBarrier(const Context& ctx, VkCommandBuffer cmd, Image& image, VkImageLayout newLayout,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess, VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT);
// One global memory barrier (synchronization2): what srcStage wrote before, visible to dstStage.
void memoryBarrier(const Context& ctx, VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);
void setViewportScissor(const Context& ctx, VkCommandBuffer cmd, uint32_t width, uint32_t height);

// The standard sample locations of the Vulkan spec ("Multisampling", standard sample
// locations table) for 1, 2, 4, 8 and 16 samples, as (x, y) in [0,1) within the pixel, y
// down. Empty for other counts. Valid when DeviceLimits::standardSampleLocations.
std::span<const float[2]> standardSampleLocations(VkSampleCountFlagBits samples);

// Column-major matrix taking 2D points (x, y, 0, 1) of a y-up space to Vulkan clip space,
// so that a point lands at pixel (originX + scale * x, originY - scale * y) of a
// width x height framebuffer (pixel y grows downwards).
void planeToClip(double scale, double originX, double originY, uint32_t width, uint32_t height, float out[16]);

// ---- PNG ------------------------------------------------------------------------------------

struct ImageRGBA8 {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> pixels;  // width * height * 4, top row first
};
Status writePng(const std::string& path, const ImageRGBA8& image);
Expected<ImageRGBA8> readPng(const std::string& path);

// ---- Frames in flight, per-frame upload, GPU timing -----------------------------------------

// A region of host-visible memory handed out for one frame.
struct UploadSlice {
  void* data = nullptr;
  VkDeviceAddress address = 0;
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceSize offset = 0;
};

// Per-frame bump allocator. When a frame needs more than the current block it opens another
// (nothing is dropped, earlier slices stay valid); when the frame slot comes round again the
// blocks are merged into one block of the summed size, so a steady state allocates nothing.
// Out of memory for a new block: VulkanError, and the arena and its slices stay as they were.
struct UploadArena {
  std::vector<Buffer> blocks;  // blocks.back() is the one being filled
  // Buffers the frame's commands may still read that their owner replaced (a glyph table
  // grown in a command buffer): destroyed by the next resetUploadArena, after the fence.
  std::vector<Buffer> retired;
  VkDeviceSize used = 0;  // in blocks.back()
  VkDeviceSize peak = 0;  // bytes handed out this frame, all blocks
};
UploadSlice allocateUpload(const Context& ctx, UploadArena& arena, VkDeviceSize size, VkDeviceSize alignment = 16);

// Where a frame's transient data goes: meshtext's UploadArena of the frame's slot (`arena`,
// Frame::upload), or an engine's own per-frame ring (`allocate` and `retire`, with `user`).
// The engine's slices must be host-visible and coherent, mapped (`data`), from a buffer made
// with STORAGE_BUFFER, SHADER_DEVICE_ADDRESS, TRANSFER_SRC and INDIRECT_BUFFER (the text
// system's indirect renderer draws its commands from there) usage (`address`, `buffer`,
// `offset`), `alignment`-aligned, and stay valid until the GPU has finished the frame. A buffer
// handed to `retire` may still be read by the frame's commands: destroy it (destroyBuffer, or
// vkDestroyBuffer + vkFreeMemory) once the frame's fence has signalled.
struct FrameUpload {
  UploadArena* arena = nullptr;
  UploadSlice (*allocate)(void* user, VkDeviceSize bytes, VkDeviceSize alignment) = nullptr;
  void (*retire)(void* user, const Buffer& buffer) = nullptr;
  void* user = nullptr;
};
// From `upload.arena`, else `upload.allocate`; a VulkanError when memory runs out.
UploadSlice allocateUpload(const Context& ctx, const FrameUpload& upload, VkDeviceSize size,
                           VkDeviceSize alignment = 16);
// Hands `buffer` to the frame (destroyed when the frame's memory is next reset) and nulls it.
void retireBuffer(const FrameUpload& upload, Buffer& buffer);
void resetUploadArena(const Context& ctx, UploadArena& arena);  // frame's fence must have signalled
void destroyUploadArena(const Context& ctx, UploadArena& arena);

struct GpuRegionTime {
  std::string name;
  double ms = 0;
};

constexpr uint32_t kMaxGpuRegionsPerFrame = 64;

struct CpuTimer {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  double elapsedMs() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
};

struct Frame {
  VkCommandPool pool = VK_NULL_HANDLE;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;
  UploadArena upload;
  VkQueryPool timestamps = VK_NULL_HANDLE;
  std::vector<std::string> regionNames;     // region i uses timestamps 2i and 2i+1
  std::vector<GpuRegionTime> lastGpuTimes;  // of the previous use of this slot
  uint64_t frameNumber = 0;
  bool submitted = false;
  CpuTimer recordTimer;    // started when the command buffer is begun
  double cpuRecordMs = 0;  // begin -> submitFrame of this frame: the CPU's recording time
  double cpuSubmitMs = 0;  // vkEndCommandBuffer + vkQueueSubmit of this frame
};

struct FrameRing {
  std::vector<Frame> frames;
  uint32_t current = 0;
  uint64_t frameCounter = 0;
};

FrameRing createFrameRing(const Context& ctx, uint32_t framesInFlight = 2);
// Waits for the submitted frames without throwing (a lost device answers its waits at once,
// with VK_ERROR_DEVICE_LOST, which is ignored here), then destroys. Clean after a VulkanError.
void destroyFrameRing(const Context& ctx, FrameRing& ring);
// Waits for the slot's previous submission, collects its GPU times, resets its upload arena
// and begins its command buffer.
Frame& beginFrame(const Context& ctx, FrameRing& ring);
// Semaphores of a frame that presents (window.h): wait before `waitStage`, signal at the end.
struct SubmitSemaphores {
  VkSemaphore wait = VK_NULL_HANDLE;
  VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_TRANSFER_BIT;
  VkSemaphore signal = VK_NULL_HANDLE;
};
// Ends and submits the frame's command buffer (signalling its fence). On a VulkanError the
// frame counts as not submitted (nothing waits for it) and the ring stays on its slot.
void submitFrame(const Context& ctx, FrameRing& ring, Frame& frame, const SubmitSemaphores& semaphores = {});
// Waits for every submitted frame and collects their GPU times.
void waitFrames(const Context& ctx, FrameRing& ring);

// GPU timestamps around a region of the frame's command buffer; times are read back when
// the slot is next waited for (Frame::lastGpuTimes). Returns the region's id.
uint32_t beginGpuRegion(const Context& ctx, Frame& frame, const char* name);
void endGpuRegion(const Context& ctx, Frame& frame, uint32_t region);

// ---- Pipeline statistics (tests prove "one draw, nothing lost" from the GPU's counts) -------

struct PipelineStats {
  uint64_t taskInvocations = 0;
  uint64_t meshInvocations = 0;  // one per mesh workgroup invocation (workgroups * size)
  uint64_t fragmentInvocations = 0;
  uint64_t clippingPrimitives = 0;
};

struct PipelineStatsQuery {
  VkQueryPool pool = VK_NULL_HANDLE;
  bool mesh = false;  // task/mesh counters included
};
// Error when the device lacks pipelineStatisticsQuery.
Expected<PipelineStatsQuery> createPipelineStatsQuery(const Context& ctx);
void destroyPipelineStatsQuery(const Context& ctx, PipelineStatsQuery& query);
void resetPipelineStats(const Context& ctx, VkCommandBuffer cmd, const PipelineStatsQuery& query);  // outside rendering
void beginPipelineStats(const Context& ctx, VkCommandBuffer cmd, const PipelineStatsQuery& query);
void endPipelineStats(const Context& ctx, VkCommandBuffer cmd, const PipelineStatsQuery& query);
PipelineStats readPipelineStats(const Context& ctx, const PipelineStatsQuery& query);  // waits

// ---- Pipelines (docs/CONTRIBUTING.md §5: a pipeline is one call) ----------------------------

struct ShaderCode {
  const uint32_t* words = nullptr;
  size_t bytes = 0;
};
template <size_t N>
constexpr ShaderCode shaderCode(const uint32_t (&words)[N]) {
  return ShaderCode{words, N * sizeof(uint32_t)};
}

enum class BlendMode { Opaque, PremultipliedAlpha };

struct PipelineDesc {
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkFormat colorFormat = VK_FORMAT_R8G8B8A8_UNORM;
  VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;  // UNDEFINED: none
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_4_BIT;
  float minSampleShading = 0.0f;  // > 0 turns sample-rate shading on
  BlendMode blend = BlendMode::PremultipliedAlpha;
  bool depthTest = false;
  bool depthWrite = false;
  VkCompareOp depthCompare = VK_COMPARE_OP_LESS;
  VkCullModeFlags cullMode = VK_CULL_MODE_NONE;
  // Null: for dynamic rendering with the formats above. Else the render pass and subpass the
  // pipeline is drawn in (its attachments must have those formats and sample count).
  VkRenderPass renderPass = VK_NULL_HANDLE;
  uint32_t subpass = 0;
  std::vector<VkSpecializationMapEntry> specialization;  // applied to every stage
  std::vector<uint8_t> specializationData;
  VkPipelineCache cache = VK_NULL_HANDLE;  // the engine's (createPipelineCache), or none
};

// A pipeline cache for PipelineDesc::cache / TextPipelineDesc::pipelineCache, started from
// `data` (what pipelineCacheData saved, on this or an earlier run). Data that does not fit
// this device — shorter than its header, another header version, vendor, device or
// pipelineCacheUUID (VkPipelineCacheHeaderVersionOne) — is not passed to the driver: the cache
// starts empty and `ignored` (when given) says why. Empty data: an empty cache, `ignored` empty.
VkPipelineCache createPipelineCache(const Context& ctx, std::span<const uint8_t> data = {},
                                    std::string* ignored = nullptr);
// The cache's contents (vkGetPipelineCacheData), for the engine to save.
std::vector<uint8_t> pipelineCacheData(const Context& ctx, VkPipelineCache cache);
void destroyPipelineCache(const Context& ctx, VkPipelineCache& cache);

// Task stage optional (words == nullptr).
VkPipeline createMeshPipeline(const Context& ctx, const PipelineDesc& desc, ShaderCode task, ShaderCode mesh,
                              ShaderCode fragment);

struct VertexInput {
  std::vector<VkVertexInputBindingDescription> bindings;
  std::vector<VkVertexInputAttributeDescription> attributes;
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
};
VkPipeline createVertexPipeline(const Context& ctx, const PipelineDesc& desc, const VertexInput& input,
                                ShaderCode vertex, ShaderCode fragment);

// A compute pipeline; of `desc` only the layout and the specialization constants are used.
VkPipeline createComputePipeline(const Context& ctx, const PipelineDesc& desc, ShaderCode compute);

// Destroys a pipeline and its layout (either may be null) and nulls both.
void destroyPipeline(const Context& ctx, VkPipeline& pipeline, VkPipelineLayout& layout);

VkPipelineLayout createPipelineLayout(const Context& ctx, uint32_t pushConstantBytes, VkShaderStageFlags pushStages,
                                      std::span<const VkDescriptorSetLayout> setLayouts = {});

// ---- inline ---------------------------------------------------------------------------------

template <class F>
void submitOneShot(const Context& ctx, F&& record) {
  VkCommandBuffer cmd = beginOneShot(ctx);
  record(cmd);
  endOneShot(ctx, cmd);
}

}  // namespace meshtext
