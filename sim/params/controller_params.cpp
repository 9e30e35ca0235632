#include "sim/params/controller_params.hpp"

namespace dctsync::sim {

using config::FormatNumber;

void SyncControllerParams::Check(const config::Checker& c) const {
  c.Require(f_0_N <= f_ss_N, "f_0_N", f_0_N, "N", "must be <= f_ss_N (" + FormatNumber(f_ss_N) + " N)");
  c.Require(f_ss_N <= f_max_N, "f_ss_N", f_ss_N, "N", "must be <= f_max_N (" + FormatNumber(f_max_N) + " N)");
  c.Require(f_end_N <= f_max_N, "f_end_N", f_end_N, "N", "must be <= f_max_N (" + FormatNumber(f_max_N) + " N)");
  c.Require(k_s_lo_N_per_s <= k_s_hi_N_per_s, "k_s_lo_N_per_s", k_s_lo_N_per_s, "N/s",
            "must be <= k_s_hi_N_per_s (" + FormatNumber(k_s_hi_N_per_s) + " N/s)");
}

}  // namespace dctsync::sim
