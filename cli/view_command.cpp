#include "cli/view_command.hpp"

#include "image/image_io.hpp"
#include "platform/interrupt.hpp"
#include "platform/terminal.hpp"

#include <unistd.h>

#include <exception>
#include <iostream>

namespace hillray::cli {

int viewCommand(const ViewOptions& options) {
  const platform::InterruptScope interrupt;  // a picture is never cut off half-written
  const bool terminal = platform::isTerminal(STDOUT_FILENO);
  const std::optional<PictureProtocol> protocol =
      choosePictureProtocol(options.format, STDOUT_FILENO, /*symbolsWhenNotTerminal=*/true);
  int status = 0;
  for (const std::filesystem::path& path : options.images) {
    if (interrupt.requested()) return 130;
    Image8 image;
    try {
      image = readImage8(path);
    } catch (const std::exception& error) {
      std::cerr << "hillray: error: " << error.what() << "\n";
      status = 1;
      continue;
    }
    const std::string title =
        path.string() + " (" + std::to_string(image.width) + "x" + std::to_string(image.height) + ")\n";
    platform::writeAll(STDOUT_FILENO, title);
    if (!protocol) continue;
    // A picture that cannot be drawn (libchafa's module missing, stdout closed) ends the
    // command: the next would fail the same way.
    try {
      if (terminal) {
        TerminalPicture picture(STDOUT_FILENO, *protocol, /*reservedRows=*/2);
        picture.draw(image);
      } else {
        const PictureGeometry geometry =
            fitPicture(image.width, image.height, platform::terminalSizeOrDefault(STDOUT_FILENO), 2);
        platform::writeAll(STDOUT_FILENO, encodePicture(image, *protocol, geometry, terminalHasTrueColour()) + "\n");
      }
    } catch (const std::exception& error) {
      std::cerr << "hillray: error: " << error.what() << "\n";
      return 1;
    }
  }
  return interrupt.requested() ? 130 : status;
}

}  // namespace hillray::cli
