#include "meniscus/morphology/tiff_stack.hpp"

#include <tiffio.h>

#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "meniscus/common/error.hpp"
#include "meniscus/common/printable.hpp"

namespace meniscus::morphology {

namespace {

// libtiff's errors for one open file, kept instead of printed (TIFFOpenExt's per-file handler,
// so no process-wide handler is changed).
struct TiffMessages {
  std::string last_error;
};

int keep_error(TIFF*, void* user_data, const char* module, const char* format, va_list args) {
  char text[512];
  std::vsnprintf(text, sizeof text, format, args);
  auto& messages = *static_cast<TiffMessages*>(user_data);
  messages.last_error = (module != nullptr ? std::string(module) + ": " : std::string()) + text;
  return 1;  // handled: nothing goes to the global handler
}

int ignore_warning(TIFF*, void*, const char*, const char*, va_list) {
  return 1;
}

struct TiffCloser {
  void operator()(TIFF* tiff) const { TIFFClose(tiff); }
};
using TiffHandle = std::unique_ptr<TIFF, TiffCloser>;

TiffHandle open_tiff(const std::filesystem::path& path, const char* mode, TiffMessages& messages) {
  TIFFOpenOptions* options = TIFFOpenOptionsAlloc();
  TIFFOpenOptionsSetErrorHandlerExtR(options, keep_error, &messages);
  TIFFOpenOptionsSetWarningHandlerExtR(options, ignore_warning, nullptr);
  TiffHandle tiff(TIFFOpenExt(path.c_str(), mode, options));
  TIFFOpenOptionsFree(options);
  return tiff;
}

std::optional<double> voxel_size_of(TIFF* tiff) {
  float resolution = 0;
  std::uint16_t unit = RESUNIT_NONE;
  if (TIFFGetField(tiff, TIFFTAG_XRESOLUTION, &resolution) != 1 || !(resolution > 0)) {
    return std::nullopt;
  }
  TIFFGetFieldDefaulted(tiff, TIFFTAG_RESOLUTIONUNIT, &unit);
  if (unit == RESUNIT_CENTIMETER) return 0.01 / resolution;
  if (unit == RESUNIT_INCH) return 0.0254 / resolution;
  return std::nullopt;
}

}  // namespace

TiffStack read_tiff_stack(const std::filesystem::path& path) {
  const std::string source = printable(path.string());
  TiffMessages messages;
  const TiffHandle tiff = open_tiff(path, "r", messages);
  if (!tiff) {
    throw InputError(source, "cannot open as a TIFF stack: " + printable(messages.last_error));
  }
  TiffStack stack;
  std::size_t page = 0;
  do {
    const std::string where = "page " + std::to_string(page + 1);
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::uint16_t bits = 0;
    std::uint16_t samples = 1;
    std::uint16_t format = SAMPLEFORMAT_UINT;
    TIFFGetField(tiff.get(), TIFFTAG_IMAGEWIDTH, &width);
    TIFFGetField(tiff.get(), TIFFTAG_IMAGELENGTH, &height);
    TIFFGetFieldDefaulted(tiff.get(), TIFFTAG_BITSPERSAMPLE, &bits);
    TIFFGetFieldDefaulted(tiff.get(), TIFFTAG_SAMPLESPERPIXEL, &samples);
    TIFFGetFieldDefaulted(tiff.get(), TIFFTAG_SAMPLEFORMAT, &format);
    if (samples != 1 || (bits != 8 && bits != 16) || format != SAMPLEFORMAT_UINT) {
      throw InputError(source, where +
                                   ": expected one 8- or 16-bit unsigned sample per pixel "
                                   "(a label image), got " +
                                   std::to_string(samples) + " sample(s) of " +
                                   std::to_string(bits) + " bits");
    }
    if (TIFFIsTiled(tiff.get())) {
      throw InputError(source, where + ": tiled pages are not read; expected strips");
    }
    const VoxelType dtype = bits == 8 ? VoxelType::uint8 : VoxelType::uint16;
    if (page == 0) {
      stack.shape.ny = height;
      stack.shape.nx = width;
      stack.dtype = dtype;
      stack.voxel_size_m = voxel_size_of(tiff.get());
    } else if (height != stack.shape.ny || width != stack.shape.nx || dtype != stack.dtype) {
      throw InputError(
          source, where + ": " + std::to_string(width) + " x " + std::to_string(height) +
                      " pixels of " + std::to_string(bits) + " bits, expected the first page's " +
                      std::to_string(stack.shape.nx) + " x " + std::to_string(stack.shape.ny));
    }
    std::vector<std::uint8_t> row(static_cast<std::size_t>(TIFFScanlineSize(tiff.get())));
    for (std::uint32_t y = 0; y < height; ++y) {
      if (TIFFReadScanline(tiff.get(), row.data(), y, 0) < 0) {
        throw InputError(source, where + ", row " + std::to_string(y + 1) +
                                     ": cannot be read (a truncated or damaged TIFF?): " +
                                     printable(messages.last_error));
      }
      for (std::uint32_t x = 0; x < width; ++x) {
        // libtiff hands 16-bit samples over in the host's byte order.
        std::uint16_t value = row[x];
        if (bits == 16) std::memcpy(&value, &row[2 * x], sizeof value);
        stack.values.push_back(value);
      }
    }
    ++page;
  } while (TIFFReadDirectory(tiff.get()) == 1);
  if (!messages.last_error.empty() && page > 0) {
    // A broken link to the next page: the stack was cut short.
    throw InputError(source, "after page " + std::to_string(page) +
                                 ": the next page cannot be read (a truncated TIFF?): " +
                                 printable(messages.last_error));
  }
  stack.shape.nz = page;
  return stack;
}

void write_tiff_stack(const std::filesystem::path& path, const VolumeShape& shape, VoxelType dtype,
                      std::span<const std::uint16_t> values, double voxel_size_m) {
  TiffMessages messages;
  const TiffHandle tiff = open_tiff(path, "w", messages);
  if (!tiff) throw std::runtime_error(path.string() + ": cannot write: " + messages.last_error);
  const std::uint16_t bits = dtype == VoxelType::uint8 ? 8 : 16;
  const auto resolution = static_cast<float>(0.01 / voxel_size_m);
  std::vector<std::uint8_t> row(shape.nx * bits / 8);
  for (std::size_t z = 0; z < shape.nz; ++z) {
    TIFFSetField(tiff.get(), TIFFTAG_IMAGEWIDTH, static_cast<std::uint32_t>(shape.nx));
    TIFFSetField(tiff.get(), TIFFTAG_IMAGELENGTH, static_cast<std::uint32_t>(shape.ny));
    TIFFSetField(tiff.get(), TIFFTAG_BITSPERSAMPLE, bits);
    TIFFSetField(tiff.get(), TIFFTAG_SAMPLESPERPIXEL, std::uint16_t{1});
    TIFFSetField(tiff.get(), TIFFTAG_SAMPLEFORMAT, std::uint16_t{SAMPLEFORMAT_UINT});
    TIFFSetField(tiff.get(), TIFFTAG_PHOTOMETRIC, std::uint16_t{PHOTOMETRIC_MINISBLACK});
    TIFFSetField(tiff.get(), TIFFTAG_PLANARCONFIG, std::uint16_t{PLANARCONFIG_CONTIG});
    TIFFSetField(tiff.get(), TIFFTAG_ROWSPERSTRIP, static_cast<std::uint32_t>(shape.ny));
    TIFFSetField(tiff.get(), TIFFTAG_XRESOLUTION, resolution);
    TIFFSetField(tiff.get(), TIFFTAG_YRESOLUTION, resolution);
    TIFFSetField(tiff.get(), TIFFTAG_RESOLUTIONUNIT, std::uint16_t{RESUNIT_CENTIMETER});
    TIFFSetField(tiff.get(), TIFFTAG_SUBFILETYPE, std::uint32_t{FILETYPE_PAGE});
    TIFFSetField(tiff.get(), TIFFTAG_PAGENUMBER, static_cast<std::uint16_t>(z),
                 static_cast<std::uint16_t>(shape.nz));
    for (std::size_t y = 0; y < shape.ny; ++y) {
      for (std::size_t x = 0; x < shape.nx; ++x) {
        const std::uint16_t value = values[shape.index(z, y, x)];
        if (bits == 8) {
          row[x] = static_cast<std::uint8_t>(value);
        } else {
          std::memcpy(&row[2 * x], &value, sizeof value);
        }
      }
      if (TIFFWriteScanline(tiff.get(), row.data(), static_cast<std::uint32_t>(y), 0) < 0) {
        throw std::runtime_error(path.string() + ": cannot write: " + messages.last_error);
      }
    }
    if (TIFFWriteDirectory(tiff.get()) != 1) {
      throw std::runtime_error(path.string() + ": cannot write: " + messages.last_error);
    }
  }
}

}  // namespace meniscus::morphology
