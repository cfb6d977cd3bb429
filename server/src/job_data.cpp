#include "disph/server/job_data.hpp"

#include "disph/server/handlers.hpp"

#include <filesystem>
#include <iostream>

namespace disph::server {

DataDeleteResult delete_job_data(const Config& config, Store& store, const std::string& id) {
    DataDeleteResult r = store.mark_data_deleted(id);
    if (r.outcome == DataDeleteResult::Outcome::deleted) std::filesystem::remove_all(job_dir(config, id));
    return r;
}

int apply_retention(const Config& config, Store& store) {
    if (!(config.retention.finished_days > 0.0)) return 0;
    int deleted = 0;
    for (const auto& id : store.finished_before(config.retention.finished_days)) {
        try {
            delete_job_data(config, store, id);
            ++deleted;
        } catch (const std::exception& e) {
            std::cerr << "disphd: retention: job " << id << ": " << e.what() << std::endl;
        }
    }
    return deleted;
}

}  // namespace disph::server
