// StmUsart against fake USART/DMA/NVIC registers: the baud divider, the
// interrupt receive path, and the DMA ring (circular stream, write position
// from NDTR) with wrap-around — the test plays the DMA controller by writing
// the ring and counting NDTR down as RM0090 9.3.10 describes.
#include "FakeRegisters.h"

#include "firmware/ports/stm32f405/StmUsart.h"

#include <QtTest>

#include <vector>

using namespace ssl::fw::stm32;
using fwtest::Fake;

namespace {
std::vector<uint8_t> readAll(StmUsart& u)
{
    std::vector<uint8_t> out(2048);
    out.resize(u.read(out.data(), out.size()));
    return out;
}
} // namespace

class TestStm32Usart : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void baudDivider()
    {
        // BRR = f_pclk / baud with 4 fraction bits (OVER8 = 0), i.e. rounded divisor:
        // 84 MHz: 729.17 -> 729 (mantissa 45, fraction 9); 42 MHz: 364.58 -> 365; 16 MHz: 138.9 -> 139
        QCOMPARE(StmUsart::brrFor(84000000, 115200), 729u);
        QCOMPARE(StmUsart::brrFor(42000000, 115200), 365u);
        QCOMPARE(StmUsart::brrFor(16000000, 115200), 139u);
    }

    void interruptReceive()
    {
        Fake<UsartRegs> usart;
        Fake<NvicRegs> nvic;
        StmUsart u(*usart, *nvic, nullptr);
        UsartConfig c;
        c.pclkHz = 84000000;
        c.irq = 37; // USART1
        c.rxMode = RxMode::Dma; // asked for, but without a DMA block: interrupt
        u.init(c);
        QCOMPARE(u.rxMode(), RxMode::Interrupt);
        QCOMPARE(uint32_t(usart->BRR), 729u);
        QCOMPARE(uint32_t(usart->CR1), 0x2000u | 0x8u | 0x4u | 0x20u); // UE TE RE RXNEIE
        QCOMPARE(uint32_t(nvic->ISER[1]), 1u << 5);                   // IRQ 37
        QCOMPARE(int(nvic->IP[37]), int(StmUsart::kIrqPriority));

        QCOMPARE(u.onRxInterrupt(), 0u); // nothing received
        for (uint8_t b : {uint8_t(0x7E), uint8_t(0x00), uint8_t(0x41)}) {
            usart->SR = usart::kSrRxne;
            usart->DR = b;
            QCOMPARE(u.onRxInterrupt(), 1u);
        }
        QCOMPARE(readAll(u), (std::vector<uint8_t>{0x7E, 0x00, 0x41}));
        // an overrun alone: a byte lost in hardware, counted
        usart->SR = usart::kSrOre;
        QCOMPARE(u.onRxInterrupt(), 0u);
        QCOMPARE(u.rxOverflows(), 1u);
        // a full ring drops and counts
        for (size_t i = 0; i < StmUsart::kRxCapacity + 3; ++i) {
            usart->SR = usart::kSrRxne;
            usart->DR = uint32_t(i & 0xFF);
            u.onRxInterrupt();
        }
        QCOMPARE(u.rxOverflows(), 4u);
        const std::vector<uint8_t> got = readAll(u);
        QCOMPARE(got.size(), StmUsart::kRxCapacity);
        QCOMPARE(int(got.back()), int((StmUsart::kRxCapacity - 1) & 0xFF));
    }

    void dmaRing()
    {
        Fake<UsartRegs> usart;
        Fake<NvicRegs> nvic;
        Fake<DmaRegs> dma;
        StmUsart u(*usart, *nvic, &*dma);
        UsartConfig c;
        c.pclkHz = 42000000;
        c.irq = 39;
        c.rxMode = RxMode::Dma;
        c.dma = DmaStream{1, 1, 4}; // USART3_RX: DMA1 stream 1 channel 4
        u.init(c);
        QCOMPARE(u.rxMode(), RxMode::Dma);
        const DmaStreamRegs& s = dma->S[1];
        // CHSEL 4 << 25 | PL high 2 << 16 | MINC | CIRC | EN; P->M, bytes
        QCOMPARE(uint32_t(s.CR), (4u << 25) | (2u << 16) | (1u << 10) | (1u << 8) | 1u);
        QCOMPARE(uint32_t(s.NDTR), uint32_t(StmUsart::kRxCapacity));
        QCOMPARE(uint32_t(s.PAR), uint32_t(reinterpret_cast<uintptr_t>(&usart->DR)));
        QCOMPARE(uint32_t(s.M0AR), uint32_t(reinterpret_cast<uintptr_t>(u.rxRing())));
        QCOMPARE(uint32_t(dma->LIFCR), 0x3Du << 6); // stream 1's flags cleared
        QCOMPARE(uint32_t(usart->CR3), 1u << 6);      // DMAR
        QCOMPARE(uint32_t(usart->CR1), 0x2000u | 0x8u | 0x4u); // no RXNE interrupt
        QCOMPARE(uint32_t(nvic->ISER[1]), 0u);

        // the "DMA" writes 500 bytes
        uint32_t written = 0;
        const auto dmaWrite = [&](size_t n) {
            for (size_t i = 0; i < n; ++i) {
                u.rxRing()[written % StmUsart::kRxCapacity] = uint8_t(written * 7);
                ++written;
            }
            // NDTR counts down and reloads at 0
            dma->S[1].NDTR = uint32_t(StmUsart::kRxCapacity - written % StmUsart::kRxCapacity);
        };
        QCOMPARE(readAll(u).size(), size_t(0));
        dmaWrite(500);
        std::vector<uint8_t> got = readAll(u);
        QCOMPARE(got.size(), size_t(500));
        QCOMPARE(int(got[499]), int(uint8_t(499 * 7)));
        // 20 more wrap round the end of the ring
        dmaWrite(20);
        got = readAll(u);
        QCOMPARE(got.size(), size_t(20));
        for (size_t i = 0; i < 20; ++i) {
            QCOMPARE(int(got[i]), int(uint8_t((500 + i) * 7)));
        }
        // exactly to the end: NDTR reloaded to the capacity = position 0
        dmaWrite(StmUsart::kRxCapacity - 520 % StmUsart::kRxCapacity);
        QCOMPARE(uint32_t(dma->S[1].NDTR), uint32_t(StmUsart::kRxCapacity));
        QCOMPARE(readAll(u).size(), StmUsart::kRxCapacity - 8);
        // read in pieces
        dmaWrite(10);
        uint8_t piece[4];
        QCOMPARE(u.read(piece, 4), size_t(4));
        QCOMPARE(int(piece[0]), int(uint8_t(1024 * 7)));
        QCOMPARE(readAll(u).size(), size_t(6));
    }

    void transmitRing()
    {
        Fake<UsartRegs> usart;
        Fake<NvicRegs> nvic;
        StmUsart u(*usart, *nvic, nullptr);
        u.init(UsartConfig{});
        const uint8_t frame[3] = {1, 2, 3};
        QCOMPARE(u.write(frame, 3), size_t(3));
        usart->SR = 0; // TXE low: the register is busy
        u.pumpTx();
        QCOMPARE(uint32_t(usart->DR), 0u);
        usart->SR = usart::kSrTxe; // a fake's TXE stays set: all three go, last one stays in DR
        u.pumpTx();
        QCOMPARE(uint32_t(usart->DR), 3u);
        // whole frames only
        std::vector<uint8_t> big(StmUsart::kTxCapacity + 1, 0);
        QCOMPARE(u.write(big.data(), big.size()), size_t(0));
    }
};

QTEST_GUILESS_MAIN(TestStm32Usart)
#include "tst_stm32_usart.moc"
