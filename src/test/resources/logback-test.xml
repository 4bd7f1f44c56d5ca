<configuration>
  <appender name="STDERR" class="ch.qos.logback.core.ConsoleAppender">
    <target>System.err</target>
    <encoder><pattern>%d{HH:mm:ss.SSS} %-5level [%thread] %logger{20} - %msg%n</pattern></encoder>
  </appender>
  <logger name="org.llrp" level="${POSE_LTK_LOG_LEVEL:-OFF}"/>
  <root level="${POSE_LOG_LEVEL:-WARN}"><appender-ref ref="STDERR"/></root>
</configuration>
