// Exit statuses of every subcommand.
#pragma once

#include "snav/harness/campaign_report.h"

namespace snav::cli {

inline constexpr int kExitDone = 0;  // the job ran and found nothing wrong
inline constexpr int kExitFailure =
    1;  // the job ran and found a failure (a regression, a failed run)
inline constexpr int kExitBadInput = 2;  // bad input or usage; nothing was changed
inline constexpr int kExitInternal = 3;  // an error of the program itself or its libraries

/// A campaign's exit status: done when every case ran and passed.
inline int exit_status(const harness::CampaignTally& t) {
  return t.clean() ? kExitDone : kExitFailure;
}

}  // namespace snav::cli
