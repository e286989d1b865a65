/**:
  ros__parameters:
    streams: [imu0, mag0]
    imu0:
      type: imu
      input: imu/data_raw
      output: imu/data
      frame_id: base_link
      mount:
        representation: quaternion
        rotation: [1.0, 0.0, 0.0, 0.0]   # x y z w: rolled 180° (upside down)
    mag0:
      type: magnetic_field
      input: mag_ned
      output: mag
      frame_id: base_link
      preset: ned_to_enu
