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
