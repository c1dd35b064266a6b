// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/io/npz.hpp>

#include <zip.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <memory>
#include <string_view>

#include <railvib/core/error.hpp>

namespace railvib::io {

namespace {

constexpr std::string_view kMagic{"\x93NUMPY", 6};
constexpr std::size_t kWord = sizeof(double);

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& key, const std::string& reason) {
  throw InputError({file.string(), 0, 0}, key, reason);
}

// numpy.lib.format version 1.0: magic, 1, 0, header length (uint16 LE), the
// header dict padded with spaces and a '\n' so that the data start on a
// multiple of 64 bytes, then the data.
std::string npy_bytes(const std::vector<double>& values) {
  std::string dict = "{'descr': '<f8', 'fortran_order': False, 'shape': (" + std::to_string(values.size()) + ",), }";
  const std::size_t fixed = kMagic.size() + 4;
  const std::size_t total = (fixed + dict.size() + 1 + 63) / 64 * 64;
  dict.append(total - fixed - dict.size() - 1, ' ');
  dict.push_back('\n');
  std::string out;
  out.reserve(total + values.size() * kWord);
  out.append(kMagic);
  out.push_back('\x01');
  out.push_back('\x00');
  out.push_back(static_cast<char>(dict.size() & 0xff));
  out.push_back(static_cast<char>(dict.size() >> 8));
  out += dict;
  for (double v : values) {
    auto bits = std::bit_cast<std::uint64_t>(v);
    for (std::size_t b = 0; b < kWord; ++b, bits >>= 8) out.push_back(static_cast<char>(bits & 0xff));
  }
  return out;
}

// The value of `'key': ...` in a .npy header dict, up to the next top-level ',' or '}'.
std::string dict_value(std::string_view dict, std::string_view key) {
  const std::string quoted = "'" + std::string(key) + "'";
  const auto at = dict.find(quoted);
  if (at == std::string_view::npos) return {};
  auto pos = dict.find(':', at + quoted.size());
  if (pos == std::string_view::npos) return {};
  ++pos;
  int depth = 0;
  std::size_t end = pos;
  for (; end < dict.size(); ++end) {
    const char c = dict[end];
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (depth == 0 && (c == ',' || c == '}')) break;
  }
  std::string v(dict.substr(pos, end - pos));
  const auto first = v.find_first_not_of(' '), last = v.find_last_not_of(' ');
  return first == std::string::npos ? std::string{} : v.substr(first, last - first + 1);
}

std::vector<double> parse_npy(const std::filesystem::path& file, const std::string& name, const std::string& bytes) {
  auto bad = [&](const std::string& why) -> std::vector<double> { fail(file, name, why); };
  if (bytes.size() < kMagic.size() + 4 || std::string_view(bytes).substr(0, kMagic.size()) != kMagic) return bad("not a .npy array (no NUMPY magic)");
  const auto major = static_cast<unsigned char>(bytes[6]);
  std::size_t header = 0, start = 0;
  auto byte = [&](std::size_t i) { return static_cast<std::size_t>(static_cast<unsigned char>(bytes[i])); };
  if (major == 1) {
    header = byte(8) | byte(9) << 8, start = 10;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) return bad("truncated .npy header");
    header = byte(8) | byte(9) << 8 | byte(10) << 16 | byte(11) << 24, start = 12;
  } else {
    return bad(".npy format version " + std::to_string(major) + " (expected 1, 2 or 3)");
  }
  if (bytes.size() < start + header) return bad("truncated .npy header");
  const std::string_view dict(bytes.data() + start, header);
  const std::string descr = dict_value(dict, "descr"), order = dict_value(dict, "fortran_order"), shape = dict_value(dict, "shape");
  if (descr != "'<f8'") return bad("dtype " + (descr.empty() ? std::string("missing") : descr) + " (expected '<f8', little-endian float64)");
  if (order != "False" && order != "True") return bad("no fortran_order in the .npy header");
  // A 1-D shape "(n,)": digits, then ",)".
  std::size_t n = 0;
  const bool one_d = shape.size() >= 4 && shape.front() == '(' && shape.ends_with(",)") &&
                     shape.find_first_not_of("0123456789", 1) == shape.size() - 2;
  if (!one_d) return bad("shape " + (shape.empty() ? std::string("missing") : shape) + " (expected a 1-D array, (n,))");
  try {
    n = std::stoull(shape.substr(1, shape.size() - 3));
  } catch (const std::exception&) {
    return bad("shape " + shape + " is not a count");
  }
  const std::size_t data = start + header;
  if ((bytes.size() - data) / kWord != n || (bytes.size() - data) % kWord != 0) {
    return bad("holds " + std::to_string(bytes.size() - data) + " data bytes, its shape (" + std::to_string(n) + ",) needs " +
               std::to_string(n * kWord) + " (truncated?)");
  }
  std::vector<double> values(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t bits = 0;
    for (std::size_t b = kWord; b-- > 0;) bits = bits << 8 | byte(data + i * kWord + b);
    values[i] = std::bit_cast<double>(bits);
  }
  return values;
}

std::string zip_message(int code) {
  zip_error_t e;
  zip_error_init_with_code(&e, code);
  std::string s = zip_error_strerror(&e);
  zip_error_fini(&e);
  return s;
}

// The DOS time of every member: 1980-01-01 00:00 local (zip's epoch, numpy's
// own default), so that the same arrays give the same bytes.
std::time_t fixed_mtime() {
  std::tm t{};
  t.tm_year = 80, t.tm_mon = 0, t.tm_mday = 1, t.tm_hour = 0, t.tm_isdst = -1;
  return std::mktime(&t);
}

}  // namespace

void write_npz(const std::filesystem::path& file, const std::vector<std::string>& names, const std::vector<std::vector<double>>& columns) {
  if (names.size() != columns.size()) fail(file, "", "internal: " + std::to_string(names.size()) + " names for " + std::to_string(columns.size()) + " arrays");
  // libzip reads the buffers at zip_close: they live until then.
  std::vector<std::string> members;
  members.reserve(columns.size());
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (names[i].empty() || names[i].find('/') != std::string::npos) fail(file, names[i], "not an array name");
    if (columns[i].size() != columns.front().size()) fail(file, names[i], "arrays of different lengths");
    members.push_back(npy_bytes(columns[i]));
  }
  int code = 0;
  zip_t* za = zip_open(file.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
  if (za == nullptr) fail(file, "", "cannot write this file: " + zip_message(code));
  const std::time_t mtime = fixed_mtime();
  for (std::size_t i = 0; i < members.size(); ++i) {
    zip_source_t* src = zip_source_buffer(za, members[i].data(), members[i].size(), 0);
    const zip_int64_t index = src ? zip_file_add(za, (names[i] + ".npy").c_str(), src, ZIP_FL_ENC_UTF_8) : -1;
    if (index < 0) {
      if (src) zip_source_free(src);
      const std::string why = zip_strerror(za);
      zip_discard(za);
      fail(file, names[i], "cannot add this array: " + why);
    }
    const auto u = static_cast<zip_uint64_t>(index);
    // Stored, as numpy.savez: deflate saves 11 % on ground forces (noisy last
    // bits) for about 1 s per 5 MB, as long as the run itself (docs/outputs.md).
    if (zip_set_file_compression(za, u, ZIP_CM_STORE, 0) != 0 || zip_file_set_mtime(za, u, mtime, 0) != 0) {
      const std::string why = zip_strerror(za);
      zip_discard(za);
      fail(file, names[i], why);
    }
  }
  if (zip_close(za) != 0) {
    const std::string why = zip_strerror(za);
    zip_discard(za);
    fail(file, "", "cannot write this file: " + why);
  }
}

CsvTable read_npz(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) fail(file, "", "cannot open this file (no such file)");
  int code = 0;
  std::unique_ptr<zip_t, decltype(&zip_discard)> za(zip_open(file.c_str(), ZIP_RDONLY | ZIP_CHECKCONS, &code), &zip_discard);
  if (!za) fail(file, "", "not a readable .npz (zip) file (truncated, or not an .npz): " + zip_message(code));
  CsvTable t;
  t.file = file;
  // Deflate shrinks at most ~1032:1: a member declaring more than that is a
  // corrupt size field, refused before it is allocated.
  const auto bound = static_cast<zip_uint64_t>(std::filesystem::file_size(file)) * 1100 + (1u << 20);
  const zip_int64_t count = zip_get_num_entries(za.get(), 0);
  for (zip_int64_t i = 0; i < count; ++i) {
    const auto u = static_cast<zip_uint64_t>(i);
    zip_stat_t st;
    zip_stat_init(&st);
    if (zip_stat_index(za.get(), u, 0, &st) != 0 || !(st.valid & ZIP_STAT_NAME) || !(st.valid & ZIP_STAT_SIZE)) {
      fail(file, "", "member " + std::to_string(i) + ": " + zip_strerror(za.get()));
    }
    std::string name = st.name;
    if (st.size > bound) fail(file, name, "declares " + std::to_string(st.size) + " bytes, more than this file can hold (corrupt)");
    if (!name.ends_with(".npy")) fail(file, name, "not a .npy member (a railvib .npz holds one <name>.npy per column)");
    name.resize(name.size() - 4);
    std::unique_ptr<zip_file_t, decltype(&zip_fclose)> f(zip_fopen_index(za.get(), u, 0), &zip_fclose);
    if (!f) fail(file, name, std::string("cannot read this array: ") + zip_strerror(za.get()));
    std::string bytes(static_cast<std::size_t>(st.size), '\0');
    std::size_t got = 0;
    while (got < bytes.size()) {
      const zip_int64_t r = zip_fread(f.get(), bytes.data() + got, bytes.size() - got);
      if (r < 0) fail(file, name, std::string("cannot read this array: ") + zip_file_strerror(f.get()));
      if (r == 0) break;
      got += static_cast<std::size_t>(r);
    }
    // libzip checks the CRC when the last byte is read; a 0-byte read after it reports a mismatch.
    char probe = 0;
    if (got != bytes.size() || zip_fread(f.get(), &probe, 1) != 0) {
      fail(file, name, std::string("cannot read this array (truncated or corrupt): ") + zip_file_strerror(f.get()));
    }
    for (const auto& seen : t.names)
      if (seen == name) fail(file, name, "a second array of this name");
    t.columns.push_back(parse_npy(file, name, bytes));
    t.names.push_back(std::move(name));
    t.text.emplace_back();
    if (t.columns.back().size() != t.columns.front().size()) {
      fail(file, t.names.back(), "has " + std::to_string(t.columns.back().size()) + " values, " + t.names.front() + " has " +
                                     std::to_string(t.columns.front().size()) + " (the arrays of a table have one length)");
    }
  }
  if (t.names.empty()) fail(file, "", "no arrays in this .npz");
  return t;
}

}  // namespace railvib::io
