dctsync_module(dctsync_sim sim dctsync_design nlohmann_json::nlohmann_json)
