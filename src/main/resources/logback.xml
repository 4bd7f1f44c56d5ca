<configuration>
  <!-- Logs go to stderr: stdout carries the commands' output (JSON lines of `pose reader`). -->
  <appender name="STDERR" class="ch.qos.logback.core.ConsoleAppender">
    <target>System.err</target>
    <encoder><pattern>%d{HH:mm:ss.SSS} %-5level [%thread] %logger{20} - %msg%n</pattern></encoder>
  </appender>
  <root level="${POSE_LOG_LEVEL:-WARN}"><appender-ref ref="STDERR"/></root>
</configuration>
