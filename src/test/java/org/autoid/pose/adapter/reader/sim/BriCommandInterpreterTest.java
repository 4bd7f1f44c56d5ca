package org.autoid.pose.adapter.reader.sim;

import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

class BriCommandInterpreterTest {
    static final String EPC1 = "3005FB63AC1F3681EC880468";
    static final String EPC2 = "35000000A0000000000004D2";

    private final TagField field = new TagField();
    private BriCommandInterpreter bri;

    @BeforeEach
    void setUp() {
        field.setTags(List.of(SimTag.of(EPC1, 1), SimTag.of(EPC2, 2)));
        bri = new BriCommandInterpreter(field);
    }

    private List<String> run(String command) {
        return bri.execute(command, 1000);
    }

    @Test
    void readVariants() {
        assertThat(run("READ")).containsExactly("H" + EPC1, "OK>"); // default ANTS=1
        assertThat(run("ATTRIB ANTS=1,2")).containsExactly("OK>");
        assertThat(run("READ")).containsExactly("H" + EPC1, "H" + EPC2, "OK>");
        assertThat(run("READ TAGID")).containsExactly("H" + EPC1, "H" + EPC2, "OK>");
        assertThat(run("READ EPCID")).containsExactly("H" + EPC1, "H" + EPC2, "OK>");
        assertThat(run("READ ANT,EPCID")).containsExactly("1 H" + EPC1, "2 H" + EPC2, "OK>");
        assertThat(run("read ant epcid")).containsExactly("1 H" + EPC1, "2 H" + EPC2, "OK>");
        assertThat(run("READ \"TAG ID:\",TAGID")).containsExactly("TAG ID:H" + EPC1, "TAG ID:H" + EPC2, "OK>");
        assertThat(run("READ EPCID WHERE EPCID=H" + EPC2)).containsExactly("H" + EPC2, "OK>");
        assertThat(run("R WHERE EPCID=H300000")).containsExactly("OK>");
        assertThat(run("READ EPCID,COUNT")).containsExactly("H" + EPC1 + " 1", "H" + EPC2 + " 1", "OK>");
    }

    @Test
    void noTagOnlyWhenNotagrptIsOn() {
        field.setTags(List.of());
        assertThat(run("READ")).containsExactly("OK>");
        assertThat(run("ATTRIB NOTAGRPT=ON")).containsExactly("OK>");
        assertThat(run("READ")).containsExactly("NOTAG", "OK>");
    }

    @Test
    void badReadsAreErr() {
        assertThat(run("READ FOO")).containsExactly("ERR", "OK>");
        assertThat(run("READ \"unterminated")).containsExactly("ERR", "OK>");
        assertThat(run("READ WHERE")).containsExactly("ERR", "OK>");
        assertThat(run("READ WHERE EPCID=300")).containsExactly("ERR", "OK>");
        assertThat(run("READ REPORT=SOMETIMES")).containsExactly("ERR", "OK>");
    }

    @Test
    void tagTypeOtherThanGen2SeesNoGen2Tags() {
        run("ATTRIB NOTAGRPT=ON,TAGTYPE=ISO6B");
        assertThat(run("READ")).containsExactly("NOTAG", "OK>");
        run("ATTRIB TAGTYPE=EPCC1G2");
        assertThat(run("READ")).containsExactly("H" + EPC1, "OK>");
    }

    @Test
    void attribSetGetListAndErrors() {
        assertThat(run("ATTRIB ANTTRIES")).containsExactly("ANTTRIES=3", "OK>");
        assertThat(run("ATTRIB ANTTRIES=7,ANTS=1,2,3 NOTAGRPT=on")).containsExactly("OK>");
        assertThat(run("ATTRIB ANTTRIES,ANTS,NOTAGRPT")).containsExactly("ANTTRIES=7", "ANTS=1,2,3", "NOTAGRPT=ON", "OK>");
        assertThat(run("ATTRIB FOO")).containsExactly("ERR", "OK>");
        assertThat(run("ATTRIB FOO=1")).containsExactly("ERR", "OK>");
        assertThat(run("ATTRIB ANTS=9")).containsExactly("ERR", "OK>");
        assertThat(run("ATTRIB BAUD=12345")).containsExactly("ERR", "OK>");
        // a bad assignment leaves the good ones in the same command unapplied
        assertThat(run("ATTRIB ANTTRIES=4,FOO=1")).containsExactly("ERR", "OK>");
        assertThat(run("ATTRIB ANTTRIES")).containsExactly("ANTTRIES=7", "OK>");
        assertThat(run("ATTRIB")).contains("BAUD=115200", "TAGTYPE=EPCC1G2").last().isEqualTo("OK>");
    }

    @Test
    void attributesArePerConnection() {
        BriCommandInterpreter other = new BriCommandInterpreter(field);
        run("ATTRIB ANTTRIES=9");
        assertThat(other.execute("ATTRIB ANTTRIES", 0)).containsExactly("ANTTRIES=3", "OK>");
    }

    @Test
    void verPingResetAndUnknown() {
        assertThat(run("VER")).startsWith("IM5 RFID Reader Ver 9.11", "Basic Reader Interface Version 3.01").last().isEqualTo("OK>");
        assertThat(run("VERSION")).isEqualTo(run("VER"));
        assertThat(run("PING")).containsExactly("OK>");
        assertThat(run("")).containsExactly("OK>");
        run("ATTRIB ANTTRIES=9,NOTAGRPT=ON");
        assertThat(run("RESET")).containsExactly("OK>");
        assertThat(run("ATTRIB ANTTRIES,NOTAGRPT")).containsExactly("ANTTRIES=3", "NOTAGRPT=OFF", "OK>");
        assertThat(run("FROB")).containsExactly("ERR", "OK>");
        assertThat(run("PING 1")).containsExactly("ERR", "OK>");
    }

    @Test
    void commandsOver255CharactersAreErr() {
        BriCommandFramer framer = new BriCommandFramer();
        List<String> commands = new ArrayList<>();
        String ok = "READ " + " ".repeat(250);
        framer.feed((ok + "\n" + "READ" + " ".repeat(252) + "\n").getBytes(StandardCharsets.US_ASCII), 0, ok.length() + 258, true, commands::add);
        assertThat(commands).hasSize(2);
        assertThat(run(commands.get(0))).containsExactly("H" + EPC1, "OK>");
        assertThat(run(commands.get(1))).containsExactly("ERR", "OK>");
    }

    @Test
    void withTtyOnCrlfRunsTwoCommandsAndWithTtyOffOne() {
        BriCommandFramer framer = new BriCommandFramer();
        List<String> commands = new ArrayList<>();
        byte[] crlf = "PING\r\n".getBytes(StandardCharsets.US_ASCII);
        framer.feed(crlf, 0, crlf.length, bri.tty(), commands::add);
        assertThat(commands).containsExactly("PING", "");
        assertThat(commands.stream().flatMap(c -> run(c).stream())).containsExactly("OK>", "OK>");
        run("ATTRIB TTY=OFF");
        commands.clear();
        framer.feed(crlf, 0, crlf.length, bri.tty(), commands::add);
        assertThat(commands).containsExactly("PING");
    }

    @Test
    void reportEventSendsOneEventPerNewTagUntilStop() {
        assertThat(run("READ ANT,EPCID REPORT=EVENT")).containsExactly("OK>");
        assertThat(bri.tick(1000)).containsExactly("EVT:TAG 1 H" + EPC1);
        assertThat(bri.tick(1100)).isEmpty();
        run("ATTRIB ANTS=1,2");
        assertThat(bri.tick(1200)).containsExactly("EVT:TAG 2 H" + EPC2);
        // still in the tag list after leaving: no second event (manual: READ POLL clears the list)
        field.setTags(List.of());
        bri.tick(1300);
        field.setTags(List.of(SimTag.of(EPC1, 1)));
        assertThat(bri.tick(1400)).isEmpty();
        assertThat(run("READ POLL")).containsExactly("1 H" + EPC1, "2 H" + EPC2, "OK>");
        assertThat(bri.tick(1500)).containsExactly("EVT:TAG 1 H" + EPC1);
        // plain READ still answers during continuous mode
        assertThat(run("READ")).containsExactly("H" + EPC1, "OK>");
        assertThat(run("READ STOP")).containsExactly("OK>");
        field.setTags(List.of(SimTag.of(EPC2, 2)));
        assertThat(bri.tick(1600)).isEmpty();
    }

    @Test
    void reportEventAllRepeats() {
        run("READ REPORT=EVENTALL");
        assertThat(bri.tick(0)).containsExactly("EVT:TAG H" + EPC1);
        assertThat(bri.tick(50)).isEmpty();
        assertThat(bri.tick(BriCommandInterpreter.EVENTALL_REPEAT_MS)).containsExactly("EVT:TAG H" + EPC1);
    }

    @Test
    void scriptedTagsComeAndGo() {
        field.setTags(TagScript.parse(List.of("# box", EPC1 + " 1 100 200", "", EPC2 + " 1 150   # stays"), "t"));
        assertThat(bri.execute("READ", 50)).containsExactly("OK>");
        assertThat(bri.execute("READ", 160)).containsExactly("H" + EPC1, "H" + EPC2, "OK>");
        assertThat(bri.execute("READ", 200)).containsExactly("H" + EPC2, "OK>");
    }
}
