// CRC-16/CCITT-FALSE against the published check value and vectors from a
// second, independent implementation (Python's binascii.crc_hqx(data, 0xFFFF),
// which is the same polynomial/init/no-reflection definition).
#include "firmware/protocol/Crc16.h"

#include <QtTest>

#include <cstring>

using namespace ssl::fw;

class TestCrc16 : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void checkValue()
    {
        // RevEng catalogue, CRC-16/IBM-3740 (a.k.a. CRC-16/CCITT-FALSE): check = 0x29B1
        const char* s = "123456789";
        QCOMPARE(crc16CcittFalse(reinterpret_cast<const uint8_t*>(s), std::strlen(s)), uint16_t(0x29B1));
    }
    void emptyIsInit()
    {
        QCOMPARE(crc16CcittFalse(nullptr, 0), uint16_t(0xFFFF));
    }
    void moreVectors()
    {
        // binascii.crc_hqx(b"A", 0xFFFF) == 0xB915, crc_hqx(bytes(1), 0xFFFF) == 0xE1F0
        const uint8_t a[] = {'A'};
        QCOMPARE(crc16CcittFalse(a, 1), uint16_t(0xB915));
        const uint8_t zero[] = {0x00};
        QCOMPARE(crc16CcittFalse(zero, 1), uint16_t(0xE1F0));
    }
    void incremental()
    {
        const uint8_t* s = reinterpret_cast<const uint8_t*>("123456789");
        const uint16_t first = crc16CcittFalse(s, 5);
        QCOMPARE(crc16CcittFalse(s + 5, 4, first), uint16_t(0x29B1));
    }
    void constexprEvaluation()
    {
        constexpr uint8_t data[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
        static_assert(crc16CcittFalse(data, sizeof data) == 0x29B1, "usable at compile time");
    }
};

QTEST_APPLESS_MAIN(TestCrc16)
#include "tst_crc16.moc"
