# Firmware tests: host unit tests of protocol/ and core/, closed loop on the
# simulated plant, the whole firmware on HostRobot, and the QEMU end-to-end
# test of the cross-compiled image (label qemu).
set(fw_unit_tests
    tst_crc16
    tst_wire_format
    tst_xbee_frame
    tst_xbee_parser
    tst_hall_speed
    tst_speed_controller
    tst_wheel_mixer
    tst_failsafe
    tst_wheel_plant
    tst_closed_loop
    tst_robot_firmware)

foreach(t IN LISTS fw_unit_tests)
    string(REPLACE "tst_" "tst_fw_" name ${t})
    ssl_add_test(${name} SOURCES ${t}.cpp StationSide.h LIBS ssl_fw_host LABELS unit firmware TIMEOUT 60)
    target_compile_options(${name} PRIVATE ${SSL_WARNINGS})
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()

# The STM32F405 drivers against register blocks in RAM (stm32/FakeRegisters.h).
foreach(t IN ITEMS tst_stm32_clock tst_stm32_pwm tst_stm32_hall tst_stm32_usart tst_stm32_peripherals)
    string(REPLACE "tst_" "tst_fw_" name ${t})
    ssl_add_test(${name} SOURCES stm32/${t}.cpp stm32/FakeRegisters.h
                 LIBS ssl_fw_stm32_drivers ssl_fw_core LABELS unit firmware TIMEOUT 60)
    target_compile_options(${name} PRIVATE ${SSL_WARNINGS})
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/stm32)
endforeach()

# The same end-to-end test per QEMU image: (name machine image console?).
function(ssl_fw_qemu_test name machine elf console)
    ssl_add_test(${name}
        SOURCES tst_qemu_e2e.cpp StationSide.h
        LIBS ssl_fw_protocol ssl_fw_core Qt5::Network
        LABELS qemu firmware
        TIMEOUT 120)
    target_compile_options(${name} PRIVATE ${SSL_WARNINGS})
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE
        SSL_FW_QEMU_MACHINE="${machine}"
        SSL_FW_QEMU_ELF="${elf}"
        SSL_FW_QEMU_CONSOLE=${console}
        SSL_QEMU_SYSTEM_ARM="${SSL_QEMU_ARM}"
        SSL_FW_QEMU_ROBOT_ID=3)
    add_dependencies(${name} ssl_fw_mps2_image)
    # QEMU runs in wall-clock time; keep CPU-heavy tests from starving it.
    set_tests_properties(${name} PROPERTIES RUN_SERIAL ON)
endfunction()

if(SSL_FW_MPS2_ELF)
    ssl_fw_qemu_test(tst_fw_qemu_e2e mps2-an386 "${SSL_FW_MPS2_ELF}" 0)
endif()
if(SSL_FW_STM32F405_ELF)
    ssl_fw_qemu_test(tst_fw_qemu_e2e_stm32f405 netduinoplus2 "${SSL_FW_STM32F405_ELF}" 1)
endif()
