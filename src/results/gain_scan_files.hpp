// The result of `gaitlab gain-scan` (docs/feedback.md): OUT/scan.csv (one row
// per evaluated point: arm, level, delay, omega, the violation rate with its
// 95 % Wilson interval, the median feedback share and deviation, whether the
// bisection chose it), window.csv (per arm, level and delay: the window of
// omega with a violation rate at most the target, its edges and brackets, the
// omegas the trials cannot tell from the target, the share at the lower edge)
// and scan.json (the record with the study and the scan, the windows, the
// trials and the time).
#pragma once

#include <filesystem>

#include "experiments/gain_scan.hpp"
#include "io/result_record.hpp"

namespace gaitlab {

void write_gain_scan_result(const std::filesystem::path& out, ResultRecord record,
                            const StudyDefinition& study, const GainScanSettings& scan,
                            const GainScanResult& result);

}  // namespace gaitlab
