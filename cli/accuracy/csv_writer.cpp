#include "cli/accuracy/csv_writer.hpp"

#include "cli/accuracy/number_text.hpp"

namespace hillray::cli::accuracy {

std::string csvText(const std::vector<Row>& rows) {
  std::string text =
      "dial,method,setting,samples_per_pixel,seconds,rmse,psnr,max_error,share_off,"
      "edge_rmse,edge_max_error,edge_share_off\n";
  for (const Row& row : rows) {
    const ErrorMeasures& a = row.error.all;
    const ErrorMeasures& e = row.error.edges;
    const std::string samples = row.samplesPerPixel > 0 ? number(row.samplesPerPixel, 3) : "";
    text += row.dial + "," + row.method + "," + row.setting + "," + samples + "," +
            number(row.seconds, 6) + "," + number(a.rmse, 4) + "," + number(a.psnr, 2) + "," +
            number(a.maxError, 2) + "," + number(a.shareOff, 5) + "," + number(e.rmse, 4) + "," +
            number(e.maxError, 2) + "," + number(e.shareOff, 5) + "\n";
  }
  return text;
}

}  // namespace hillray::cli::accuracy
