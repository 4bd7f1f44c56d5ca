<configuration>
  <!-- Logs go to stderr: stdout carries the commands' output (JSON lines of `pose reader`). -->
  <appender name="STDERR" class="ch.qos.logback.core.ConsoleAppender">
    <target>System.err</target>
    <encoder><pattern>%d{HH:mm:ss.SSS} %-5level [%thread] %logger{20} - %msg%n</pattern></encoder>
  </appender>
  <!-- webcam-capture logs each failed native load with a stack trace; the station reports it in one line. -->
  <logger name="com.github.sarxos" level="${POSE_WEBCAM_LOG_LEVEL:-OFF}"/>
  <!-- The LLRP Toolkit logs every optional parameter it does not find at INFO; the driver reports problems in its own lines. -->
  <logger name="org.llrp" level="${POSE_LTK_LOG_LEVEL:-OFF}"/>
  <root level="${POSE_LOG_LEVEL:-WARN}"><appender-ref ref="STDERR"/></root>
</configuration>
