package org.autoid.pose.adapter.reader.sim;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.Size;
import org.autoid.pose.adapter.reader.BriFrame;
import org.autoid.pose.adapter.reader.BriLine;
import org.autoid.pose.adapter.reader.BriLineFramer;
import org.autoid.pose.adapter.reader.BriReplyParser;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.Set;
import java.util.stream.Collectors;

import static org.assertj.core.api.Assertions.assertThat;

/** The simulator's command side is pure logic too: random input never breaks it, every reply ends in one OK>. */
class SimulatorFuzzTest {

    static void checkReply(List<String> reply) {
        assertThat(reply).isNotEmpty();
        assertThat(reply.get(reply.size() - 1)).isEqualTo("OK>");
        assertThat(reply.subList(0, reply.size() - 1)).doesNotContain("OK>");
        for (String l : reply) assertThat(l.length()).isLessThanOrEqualTo(BriLineFramer.MAX_LINE);
    }

    @Property(tries = 500)
    void randomBytesAsCommands(@ForAll @Size(max = 600) byte[] bytes, @ForAll boolean tty) {
        TagField field = new TagField();
        field.setTags(List.of(SimTag.of("3005FB63AC1F3681EC880468")));
        BriCommandInterpreter bri = new BriCommandInterpreter(field);
        BriCommandFramer framer = new BriCommandFramer();
        List<String> commands = new ArrayList<>();
        framer.feed(bytes, 0, bytes.length, tty, commands::add);
        for (String c : commands) {
            checkReply(bri.execute(c, 0));
            bri.tick(0);
        }
    }

    @Property(tries = 1000)
    void briLikeCommands(@ForAll("command") String command) {
        TagField field = new TagField();
        field.setTags(List.of(SimTag.of("3005FB63AC1F3681EC880468", 1), SimTag.of("35000000A0000000000004D2", 2)));
        BriCommandInterpreter bri = new BriCommandInterpreter(field);
        checkReply(bri.execute(command, 10));
        checkReply(bri.execute("READ ANT,EPCID", 20));
        bri.tick(30);
    }

    @Property(tries = 200)
    void whatTheSimulatorSendsTheDriverParsesBack(@ForAll("epcs") Set<String> epcs) {
        TagField field = new TagField();
        field.setTags(epcs.stream().map(e -> SimTag.of(e, 1 + Math.abs(e.hashCode() % 4))).toList());
        BriCommandInterpreter bri = new BriCommandInterpreter(field);
        bri.execute("ATTRIB ANTS=1,2,3,4", 0);
        byte[] wire = FaultRenderer.render(bri.execute("READ ANT,EPCID", 0), null, new Random(1), "");
        List<BriFrame> frames = new ArrayList<>();
        new BriLineFramer().feed(wire, frames::add);
        Set<String> back = frames.stream().map(f -> BriReplyParser.parse(f.text()))
                .filter(l -> l instanceof BriLine.Tag).map(l -> ((BriLine.Tag) l).epcHex()).collect(Collectors.toSet());
        assertThat(back).isEqualTo(epcs);
    }

    @Provide
    Arbitrary<Set<String>> epcs() {
        return Arbitraries.strings().withChars("0123456789ABCDEF").ofLength(24).set().ofMaxSize(20);
    }

    @Provide
    Arbitrary<String> command() {
        Arbitrary<String> token = Arbitraries.oneOf(
                Arbitraries.of("READ", "R", "ATTRIB", "VER", "PING", "RESET", "ANT", "EPCID", "TAGID", "COUNT", "TIME",
                        "WHERE", "EPCID=H3005FB63AC1F3681EC880468", "EPCID=H30", "REPORT=EVENT", "REPORT=NO",
                        "REPORT=EVENTALL", "STOP", "POLL", "ANTS=1,2", "ANTS=", "NOTAGRPT=ON", "TTY=OFF", "TAGTYPE=ISO6B",
                        "FIELDSEP=,", "\"", "\"lit\"", ",", " ", "=", "==", "FOO"),
                Arbitraries.strings().ascii().ofMaxLength(8));
        return token.list().ofMaxSize(10).map(l -> String.join(" ", l));
    }
}
