// meshtext-render --markup: the --text is markup (meshtext/rich_text.h, "Markup"), drawn through
// the text system: the font as a family (addSystemFontFamily: a variable font's wght axis for
// <b>, its ital or slnt axis for <i>), parseMarkup, one Text with the spans, one frame, a PNG.
// Bad markup is listed on stderr with its byte offset and drawn as literal text (exit 3, as
// for invalid UTF-8); so are bad spans the text system reports.
#include "markup.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "meshtext/text.h"

namespace meshtext {

namespace {

// What the frame needs, released in reverse order however the function returns.
struct Resources {
  std::unique_ptr<Context> ctx;
  TextSystemPtr system;
  std::optional<RenderTarget> target;
  std::optional<FrameRing> ring;
  ~Resources() {
    if (ring) destroyFrameRing(*ctx, *ring);
    if (system) destroyTextSystem(*ctx, *system);
    if (target) destroyRenderTarget(*ctx, *target);
    if (ctx) destroyContext(*ctx);
  }
};

int fail(const std::string& what) {
  std::fprintf(stderr, "meshtext-render: %s\n", what.c_str());
  return 1;
}

}  // namespace

int renderMarkup(const MarkupRender& args) {
  ContextOptions co;
  co.validation = args.validation;
  auto ctx = createContext(co);
  if (!ctx) return fail(ctx.error());
  Resources r;
  r.ctx = std::move(*ctx);
  Context& c = *r.ctx;
  const VkFormat format = args.compositing == Compositing::Srgb ? VK_FORMAT_R8G8B8A8_UNORM : VK_FORMAT_R8G8B8A8_SRGB;
  TextPipelineDesc pd;
  pd.colorFormat = format;
  pd.samples = VkSampleCountFlagBits(args.msaa);
  pd.compositing = args.compositing;
  pd.antiAliasing = args.antiAliasing;
  auto created = createTextSystem(c, pd);
  if (!created) return fail(created.error());
  r.system = std::move(*created);
  TextSystem& system = *r.system;
  Expected<MarkupFonts> family = addSystemFontFamily(system, args.font);
  if (!family) return fail(family.error());

  const MarkedUpText text = parseMarkup(args.markup, *family);
  for (const MarkupError& e : text.errors)
    std::fprintf(stderr, "meshtext-render: --text markup, byte %u: %s\n", e.byte, e.message.c_str());
  TextItem item;
  item.key = 1;
  item.utf8 = text.utf8;
  item.spans = text.spans;
  item.font = family->regular;
  item.sizePx = float(args.size);
  item.positionPx[0] = args.originPx[0], item.positionPx[1] = args.originPx[1];
  item.effects = args.effects;
  std::copy(args.color, args.color + 4, item.color);
  const TextLayout& layout = measureRichText(system, item, item.utf8, item.spans);
  const uint32_t width = args.width ? args.width : uint32_t(std::ceil(2 * args.marginPx + layout.width * args.size));
  const uint32_t height = args.height ? args.height
                                      : uint32_t(std::ceil(2 * args.marginPx + layout.height * args.size));

  auto target = createRenderTarget(c, RenderTargetDesc{width, height, pd.samples, format, pd.depthFormat});
  if (!target) return fail(target.error());
  r.target = *target;
  r.ring = createFrameRing(c, 1);
  FrameRing& ring = *r.ring;
  TextView view;
  view.width = width, view.height = height;
  prepareText(c, system, TextFrameItems{.texts = std::span(&item, 1)}, view);
  bool bad = !text.errors.empty() || firstInvalidUtf8(text.utf8) != std::string::npos;
  for (const TextDiagnostic& d : textDiagnostics(system)) {
    std::fprintf(stderr, "meshtext-render: %s\n", d.message.c_str());
    bad = true;
  }
  Frame& frame = beginFrame(c, ring);
  beginRendering(c, frame.cmd, *r.target, ClearValues{});
  recordTextSystem(c, frame, system, view);
  endRendering(c, frame.cmd, *r.target);
  recordReadback(c, frame.cmd, *r.target);
  submitFrame(c, ring, frame);
  waitFrames(c, ring);
  if (args.stats) {
    const TextStats& s = textStats(system);
    std::printf("draws=%u characters=%u runs=%u spans=%zu markup_errors=%zu\n", s.draws, s.characters, s.runs,
                text.spans.size(), text.errors.size());
  }
  const Status written = writePng(args.output, ImageRGBA8{width, height, readPixels(c, *r.target)});
  if (!written) return fail(written.error());
  return bad ? 3 : 0;
}

}  // namespace meshtext
