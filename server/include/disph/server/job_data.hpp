// Deleting a finished job's data (DATA/jobs/ID): on request (DELETE /v1/jobs/ID/data) and by the retention.
#pragma once

#include "disph/server/config.hpp"
#include "disph/server/store.hpp"

#include <string>

namespace disph::server {

// Marks the job's data deleted in the store (so that it is never served or resumed again), then removes
// its directory; a repeated call removes what an interrupted one left. Throws std::filesystem::filesystem_error.
DataDeleteResult delete_job_data(const Config& config, Store& store, const std::string& id);

// The retention: deletes the data of every job finished retention.finished_days ago or earlier (none when
// that is 0); returns how many. A job whose directory cannot be removed is logged and left for the next round.
int apply_retention(const Config& config, Store& store);

}  // namespace disph::server
