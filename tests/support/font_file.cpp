#include "support/font_file.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>

namespace meshtext::test {

std::vector<uint8_t> readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}

uint32_t readBigEndian(const std::vector<uint8_t>& b, size_t at, int bytes) {
  uint32_t v = 0;
  for (int k = 0; k < bytes; ++k) v = (v << 8) | (at + k < b.size() ? b[at + k] : 0);
  return v;
}

FontMap mapFont(const std::vector<uint8_t>& b) {
  FontMap m;
  const bool collection = b.size() >= 4 && std::memcmp(b.data(), "ttcf", 4) == 0;
  const size_t dir = collection ? readBigEndian(b, 12, 4) : 0;  // offset of face 0
  const uint32_t n = readBigEndian(b, dir + 4, 2);
  m.directory = {0, dir + 12 + 16 * n};
  for (uint32_t i = 0; i < n && dir + 28 + 16 * i <= b.size(); ++i) {
    const size_t record = dir + 12 + 16 * i;
    const size_t offset = readBigEndian(b, record + 8, 4), length = readBigEndian(b, record + 12, 4);
    m.tables[std::string(reinterpret_cast<const char*>(b.data() + record), 4)] = {offset, offset + length};
  }
  return m;
}

namespace {

// Object `i` of the CFF INDEX at `at` (CFF spec, Adobe TN 5176, §5: count, offSize, count + 1
// offsets counted from the byte before the data, the data); i >= count: the INDEX's end.
ByteSpan cffIndexObject(const std::vector<uint8_t>& b, size_t at, uint32_t i) {
  const uint32_t count = readBigEndian(b, at, 2);
  if (count == 0) return {at + 2, at + 2};
  const int offSize = int(readBigEndian(b, at + 2, 1));
  const size_t dataBefore = at + 2 + size_t(count + 1) * offSize;
  auto offset = [&](uint32_t k) { return dataBefore + readBigEndian(b, at + 3 + size_t(k) * offSize, offSize); };
  if (i >= count) return {offset(count), offset(count)};
  return {offset(i), offset(i + 1)};
}

// The operand of operator `op` (one byte) in the CFF DICT [begin, end) (TN 5176, §4).
size_t cffDictOperand(const std::vector<uint8_t>& b, size_t begin, size_t end, uint8_t op) {
  int64_t operand = 0;
  for (size_t i = begin; i < end && i < b.size();) {
    const uint8_t v = b[i];
    if (v == 28) operand = int16_t(readBigEndian(b, i + 1, 2)), i += 3;
    else if (v == 29) operand = int32_t(readBigEndian(b, i + 1, 4)), i += 5;
    else if (v == 30) {  // a real: nibbles up to 0xf
      while (++i < end && (b[i] & 0x0F) != 0x0F && (b[i] >> 4) != 0x0F) {}
      ++i;
    } else if (v >= 32 && v <= 246) operand = v - 139, i += 1;
    else if (v >= 247 && v <= 250) operand = (v - 247) * 256 + b[i + 1] + 108, i += 2;
    else if (v >= 251 && v <= 254) operand = -(v - 251) * 256 - b[i + 1] - 108, i += 2;
    else if (v == op) return size_t(operand);
    else i += v == 12 ? 2 : 1;  // another operator
  }
  return 0;
}

}  // namespace

ByteSpan firstGlyphData(const std::vector<uint8_t>& b, const FontMap& map, uint32_t count) {
  const auto glyf = map.tables.find("glyf"), loca = map.tables.find("loca"), head = map.tables.find("head");
  if (glyf != map.tables.end() && loca != map.tables.end() && head != map.tables.end()) {
    const bool longOffsets = readBigEndian(b, head->second.begin + 50, 2) != 0;  // indexToLocFormat
    const size_t end = longOffsets ? readBigEndian(b, loca->second.begin + 4 * count, 4)
                                   : 2 * size_t(readBigEndian(b, loca->second.begin + 2 * count, 2));
    return {glyf->second.begin, glyf->second.begin + end};
  }
  const auto cff = map.tables.find("CFF ");
  if (cff == map.tables.end()) return {};
  const size_t at = cff->second.begin;
  const size_t names = at + readBigEndian(b, at + 2, 1);  // the Name INDEX follows the header
  const size_t topDicts = cffIndexObject(b, names, UINT32_MAX).end;
  const ByteSpan top = cffIndexObject(b, topDicts, 0);
  const size_t charStrings = cffDictOperand(b, top.begin, top.end, 17);  // CharStrings offset
  if (charStrings == 0 || count == 0) return {};
  return {at + charStrings, cffIndexObject(b, at + charStrings, count - 1).end};
}

std::vector<uint8_t> withGlyphCount(std::vector<uint8_t> bytes, uint16_t count) {
  const FontMap map = mapFont(bytes);
  const auto maxp = map.tables.find("maxp");
  if (maxp != map.tables.end() && maxp->second.begin + 6 <= bytes.size()) {
    bytes[maxp->second.begin + 4] = uint8_t(count >> 8);
    bytes[maxp->second.begin + 5] = uint8_t(count);
  }
  return bytes;
}

}  // namespace meshtext::test
