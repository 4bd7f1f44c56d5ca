<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <groupId>org.autoid</groupId>
  <artifactId>pose</artifactId>
  <version>0.1.0-SNAPSHOT</version>
  <name>pose station</name>
  <description>Pose identification of boxes from RFID, ONS/PML and one overhead camera (MIT Auto-ID Center white paper)</description>

  <properties>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <junit.version>5.14.1</junit.version>
    <jackson.version>2.23.0</jackson.version>
    <javafx.version>21.0.12</javafx.version>
  </properties>

  <!-- (issue 14) one netty for the MQTT client and the embedded broker (moquette 0.17 asks for 4.1.93) -->
  <dependencyManagement>
    <dependencies>
      <dependency><groupId>io.netty</groupId><artifactId>netty-bom</artifactId><version>4.1.141.Final</version><type>pom</type><scope>import</scope></dependency>
    </dependencies>
  </dependencyManagement>

  <dependencies>
    <dependency><groupId>info.picocli</groupId><artifactId>picocli</artifactId><version>4.7.7</version></dependency>
    <dependency><groupId>com.fasterxml.jackson.core</groupId><artifactId>jackson-databind</artifactId><version>${jackson.version}</version></dependency>
    <dependency><groupId>com.fasterxml.jackson.dataformat</groupId><artifactId>jackson-dataformat-csv</artifactId><version>${jackson.version}</version></dependency>
    <dependency><groupId>org.slf4j</groupId><artifactId>slf4j-api</artifactId><version>2.0.17</version></dependency>
    <dependency><groupId>ch.qos.logback</groupId><artifactId>logback-classic</artifactId><version>1.5.18</version></dependency>
    <dependency><groupId>me.tongfei</groupId><artifactId>progressbar</artifactId><version>0.10.2</version></dependency>
    <dependency><groupId>org.apache.commons</groupId><artifactId>commons-math3</artifactId><version>3.6.1</version></dependency>
    <dependency><groupId>org.apache.pdfbox</groupId><artifactId>pdfbox</artifactId><version>3.0.5</version></dependency>
    <dependency><groupId>jakarta.xml.bind</groupId><artifactId>jakarta.xml.bind-api</artifactId><version>4.0.2</version></dependency>
    <dependency><groupId>org.glassfish.jaxb</groupId><artifactId>jaxb-runtime</artifactId><version>4.0.5</version></dependency>
    <dependency><groupId>dnsjava</groupId><artifactId>dnsjava</artifactId><version>3.6.3</version></dependency>
    <dependency><groupId>com.fazecast</groupId><artifactId>jSerialComm</artifactId><version>2.11.4</version></dependency>
    <!-- (issue 15) LLRP readers (Impinj, Zebra): the LLRP Toolkit's message classes; its log4j 1.x calls go to SLF4J.
         Not its MINA 1.1 network layer (the driver frames over a plain socket, docs/reader.md), and not xerces 2.4.0,
         whose JAXP service entries would replace the JDK's XML parsers for the PML reader. -->
    <dependency><groupId>org.llrp</groupId><artifactId>ltkjava</artifactId><version>1.0.0.7</version>
      <exclusions>
        <exclusion><groupId>log4j</groupId><artifactId>log4j</artifactId></exclusion>
        <exclusion><groupId>org.apache.mina</groupId><artifactId>mina-core</artifactId></exclusion>
        <exclusion><groupId>xerces</groupId><artifactId>xercesImpl</artifactId></exclusion>
      </exclusions></dependency>
    <dependency><groupId>org.slf4j</groupId><artifactId>log4j-over-slf4j</artifactId><version>2.0.17</version></dependency>
    <!-- Real cameras (station, issue 6). Its default driver needs Debian's libv4l-0 at run time; loaded only when a camera device is chosen. -->
    <dependency><groupId>com.github.sarxos</groupId><artifactId>webcam-capture</artifactId><version>0.3.12</version></dependency>
    <!-- (issue 20) RTSP / H.264 / H.265 and GStreamer pipelines through the system GStreamer 1.22 (JNA bindings; loaded only for rtsp:// and camera pipelines) -->
    <dependency><groupId>org.freedesktop.gstreamer</groupId><artifactId>gst1-java-core</artifactId><version>1.4.0</version></dependency>
    <!-- (issue 7) the operator's window; only the no-argument path touches these classes -->
    <dependency><groupId>org.openjfx</groupId><artifactId>javafx-controls</artifactId><version>${javafx.version}</version></dependency>
    <dependency><groupId>org.openjfx</groupId><artifactId>javafx-fxml</artifactId><version>${javafx.version}</version></dependency>
    <!-- (issue 14) the site over MQTT: client (MQTT 5, automatic reconnect) and the embedded demo broker -->
    <dependency><groupId>com.hivemq</groupId><artifactId>hivemq-mqtt-client</artifactId><version>1.4.2</version></dependency>
    <!-- moquette: only its in-memory broker is used (no persistence, metrics, error reporting, websockets over TLS); its
         netty is aligned with the client's by the netty-bom (dependencyManagement), its log4j binding dropped (Logback is the binding) -->
    <dependency><groupId>io.moquette</groupId><artifactId>moquette-broker</artifactId><version>0.17</version>
      <exclusions>
        <exclusion><groupId>org.slf4j</groupId><artifactId>slf4j-reload4j</artifactId></exclusion>
        <exclusion><groupId>com.h2database</groupId><artifactId>h2-mvstore</artifactId></exclusion>
        <exclusion><groupId>com.zaxxer</groupId><artifactId>HikariCP</artifactId></exclusion>
        <exclusion><groupId>io.dropwizard.metrics</groupId><artifactId>*</artifactId></exclusion>
        <exclusion><groupId>com.librato.metrics</groupId><artifactId>*</artifactId></exclusion>
        <exclusion><groupId>com.bugsnag</groupId><artifactId>bugsnag</artifactId></exclusion>
        <exclusion><groupId>commons-codec</groupId><artifactId>commons-codec</artifactId></exclusion>
        <exclusion><groupId>io.netty</groupId><artifactId>netty-transport-native-epoll</artifactId></exclusion>
      </exclusions>
    </dependency>

    <dependency><groupId>org.junit.jupiter</groupId><artifactId>junit-jupiter</artifactId><version>${junit.version}</version><scope>test</scope></dependency>
    <dependency><groupId>org.assertj</groupId><artifactId>assertj-core</artifactId><version>3.27.7</version><scope>test</scope></dependency>
    <dependency><groupId>net.jqwik</groupId><artifactId>jqwik</artifactId><version>1.9.3</version><scope>test</scope></dependency>
    <!-- headless GUI tests: TestFX on Monocle (17.0.10: the 21.x build needs Java 21) -->
    <dependency><groupId>org.testfx</groupId><artifactId>testfx-core</artifactId><version>4.0.18</version><scope>test</scope></dependency>
    <dependency><groupId>org.testfx</groupId><artifactId>testfx-junit5</artifactId><version>4.0.18</version><scope>test</scope></dependency>
    <dependency><groupId>org.testfx</groupId><artifactId>openjfx-monocle</artifactId><version>17.0.10</version><scope>test</scope></dependency>
    <!-- the architecture as a test: core pure, adapters never reach up, no package cycles -->
    <dependency><groupId>com.tngtech.archunit</groupId><artifactId>archunit-junit5</artifactId><version>1.5.0</version><scope>test</scope></dependency>
  </dependencies>

  <build>
    <plugins>
      <!-- (issue 19) "pose version": the POM's version and the commit built, in org/autoid/pose/build.properties.
           git itself, run in the project folder: git-commit-id-maven-plugin reads the main repository's commit
           in a linked worktree (git worktree add; its issues 215, 882). No git or no checkout (a source tarball):
           the build goes on and the version line says "commit unknown". -->
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-antrun-plugin</artifactId>
        <version>3.2.0</version>
        <executions>
          <execution>
            <id>build-properties</id>
            <phase>generate-resources</phase>
            <goals><goal>run</goal></goals>
            <configuration>
              <target>
                <exec executable="git" dir="${project.basedir}" outputproperty="pose.git.commit" errorproperty="pose.git.error"
                      failonerror="false" failifexecutionfails="false">
                  <arg value="log"/><arg value="-1"/><arg value="--format=%H %cI"/>
                </exec>
                <property name="pose.git.commit" value=""/>
                <echo file="${project.build.outputDirectory}/org/autoid/pose/build.properties" encoding="UTF-8">version=${project.version}
commit=${pose.git.commit}
</echo>
              </target>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <version>3.13.0</version>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <version>3.5.4</version>
        <configuration>
          <argLine>-Xmx2g</argLine>
          <systemPropertyVariables>
            <java.awt.headless>true</java.awt.headless>
            <testfx.robot>glass</testfx.robot>
            <testfx.headless>true</testfx.headless>
            <glass.platform>Monocle</glass.platform>
            <monocle.platform>Headless</monocle.platform>
            <prism.order>sw</prism.order>
            <prism.text>t2k</prism.text>
            <!-- opening the window takes long on a loaded 2-core machine (TestFX's default is 60 s) -->
            <testfx.setup.timeout>180000</testfx.setup.timeout>
            <testfx.launch.timeout>180000</testfx.launch.timeout>
            <pose.version>${project.version}</pose.version> <!-- (issue 19) BuildVersionTest -->
          </systemPropertyVariables>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-shade-plugin</artifactId>
        <version>3.6.0</version>
        <executions>
          <execution>
            <phase>package</phase>
            <goals><goal>shade</goal></goals>
            <configuration>
              <finalName>pose</finalName>
              <createDependencyReducedPom>false</createDependencyReducedPom>
              <transformers>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
                  <mainClass>org.autoid.pose.Launcher</mainClass>
                  <manifestEntries><Multi-Release>true</Multi-Release></manifestEntries>
                </transformer>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ServicesResourceTransformer"/>
              </transformers>
              <filters>
                <filter>
                  <artifact>*:*</artifact>
                  <excludes>
                    <exclude>META-INF/*.SF</exclude>
                    <exclude>META-INF/*.DSA</exclude>
                    <exclude>META-INF/*.RSA</exclude>
                    <exclude>module-info.class</exclude>
                  </excludes>
                </filter>
              </filters>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>

  <profiles>
    <!-- (issue 19) mvn -B -P deb package: target/pose_VERSION-1_amd64.deb made by jpackage (src/deb/build-deb.sh);
         mvn -B -P deb verify also runs the package's tests (*IT, failsafe) on it. Outside the default build so
         that mvn package and mvn verify need no jpackage, fakeroot or dpkg-deb and stay as fast as before. -->
    <profile>
      <id>deb</id>
      <build>
        <plugins>
          <plugin>
            <groupId>org.codehaus.mojo</groupId>
            <artifactId>exec-maven-plugin</artifactId>
            <version>3.6.4</version>
            <executions>
              <execution>
                <id>deb</id>
                <phase>package</phase>
                <goals><goal>exec</goal></goals>
                <configuration>
                  <executable>bash</executable>
                  <arguments>
                    <argument>${project.basedir}/src/deb/build-deb.sh</argument>
                    <argument>${project.version}</argument>
                    <argument>${project.build.directory}</argument>
                  </arguments>
                </configuration>
              </execution>
            </executions>
          </plugin>
          <plugin>
            <groupId>org.apache.maven.plugins</groupId>
            <artifactId>maven-failsafe-plugin</artifactId>
            <version>3.5.4</version>
            <executions>
              <execution><goals><goal>integration-test</goal><goal>verify</goal></goals></execution>
            </executions>
            <configuration>
              <systemPropertyVariables>
                <pose.version>${project.version}</pose.version>
                <pose.target>${project.build.directory}</pose.target>
              </systemPropertyVariables>
            </configuration>
          </plugin>
        </plugins>
      </build>
    </profile>
    <!-- JMH benchmarks of the detector's stages (docs/performance.md): mvn -P jmh package -DskipTests, then
         java -jar target/benchmarks.jar. src/jmh/java is a source folder only in this profile; mvn verify never runs them. -->
    <profile>
      <id>jmh</id>
      <dependencies>
        <dependency><groupId>org.openjdk.jmh</groupId><artifactId>jmh-core</artifactId><version>1.37</version></dependency>
        <dependency><groupId>org.openjdk.jmh</groupId><artifactId>jmh-generator-annprocess</artifactId><version>1.37</version><scope>provided</scope></dependency>
      </dependencies>
      <build>
        <plugins>
          <plugin>
            <groupId>org.codehaus.mojo</groupId>
            <artifactId>build-helper-maven-plugin</artifactId>
            <version>3.6.0</version>
            <executions>
              <execution>
                <id>jmh-sources</id>
                <phase>generate-sources</phase>
                <goals><goal>add-source</goal></goals>
                <configuration><sources><source>src/jmh/java</source></sources></configuration>
              </execution>
            </executions>
          </plugin>
          <plugin>
            <groupId>org.apache.maven.plugins</groupId>
            <artifactId>maven-shade-plugin</artifactId>
            <executions>
              <execution>
                <id>benchmarks</id>
                <phase>package</phase>
                <goals><goal>shade</goal></goals>
                <configuration>
                  <finalName>benchmarks</finalName>
                  <createDependencyReducedPom>false</createDependencyReducedPom>
                  <transformers>
                    <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer"><mainClass>org.openjdk.jmh.Main</mainClass></transformer>
                    <transformer implementation="org.apache.maven.plugins.shade.resource.ServicesResourceTransformer"/>
                  </transformers>
                  <filters><filter><artifact>*:*</artifact><excludes><exclude>META-INF/*.SF</exclude><exclude>META-INF/*.DSA</exclude><exclude>META-INF/*.RSA</exclude><exclude>module-info.class</exclude></excludes></filter></filters>
                </configuration>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
  </profiles>
</project>
