dctsync_module(dctsync_design design Eigen3::Eigen)
