# End-to-end tests across subsystems.
ssl_add_test(e2e_tst_firmware_matches_design
    SOURCES tst_firmware_matches_design.cpp
    LIBS ssl_engine ssl_fw_host
    LABELS e2e firmware)
target_compile_options(e2e_tst_firmware_matches_design PRIVATE ${SSL_WARNINGS})

ssl_add_test(e2e_tst_match_loop
    SOURCES tst_match_loop.cpp
    LIBS ssl_engine
    LABELS e2e
    TIMEOUT 600)
target_compile_options(e2e_tst_match_loop PRIVATE ${SSL_WARNINGS})

# The real-field ports on one machine: SSL-Vision over UDP (127.0.0.1) and the
# XBee radio over a pseudo-terminal, station to firmware to status panel.
ssl_add_test(e2e_tst_field_in_a_box
    SOURCES tst_field_in_a_box.cpp
    LIBS ssl_app
    LABELS e2e
    TIMEOUT 300)
target_compile_options(e2e_tst_field_in_a_box PRIVATE ${SSL_WARNINGS})

# The station against vision stamped on other clocks (Unix, since start as
# grSim, offset and drifting), through the field emulator on 127.0.0.1.
ssl_add_test(e2e_tst_field_clocks
    SOURCES tst_field_clocks.cpp
    LIBS ssl_app
    LABELS e2e
    TIMEOUT 300)
target_compile_options(e2e_tst_field_clocks PRIVATE ${SSL_WARNINGS})

# The station as a client of the league's simulation protocol against its own
# simulator served on 127.0.0.1 (sim --serve), in lock step on simulated time.
ssl_add_test(e2e_tst_sim_protocol
    SOURCES tst_sim_protocol.cpp
    LIBS ssl_engine
    LABELS e2e
    TIMEOUT 300)
target_compile_options(e2e_tst_sim_protocol PRIVATE ${SSL_WARNINGS})

# The wheel workflow (step test, fit, gains, closed-loop step) through the
# station's XBee link on the pty QEMU makes for the booted mps2 image.
if(SSL_FW_MPS2_ELF)
    ssl_add_test(tst_fw_qemu_wheel
        SOURCES tst_fw_qemu_wheel.cpp
        LIBS ssl_engine
        LABELS e2e qemu firmware
        TIMEOUT 180)
    target_compile_options(tst_fw_qemu_wheel PRIVATE ${SSL_WARNINGS})
    target_compile_definitions(tst_fw_qemu_wheel PRIVATE
        SSL_FW_QEMU_MACHINE="mps2-an386"
        SSL_FW_QEMU_ELF="${SSL_FW_MPS2_ELF}"
        SSL_QEMU_SYSTEM_ARM="${SSL_QEMU_ARM}"
        SSL_FW_QEMU_ROBOT_ID=3)
    add_dependencies(tst_fw_qemu_wheel ssl_fw_mps2_image)
    set_tests_properties(tst_fw_qemu_wheel PROPERTIES RUN_SERIAL ON)
endif()
